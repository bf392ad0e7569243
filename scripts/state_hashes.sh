#!/usr/bin/env bash
# The state hashes of short runs over the engine's paths (every contact model, prescribed
# drive, a 380-sphere bed, two species, single precision, two threads), one line each:
# a change to the step that must keep the bits leaves this output unchanged.
#   scripts/state_hashes.sh [GRANUDAMP_BINARY]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/granudamp}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
short=(--set time.settle=0.05 --set time.duration=0.2)
variants=(
  "table1|"
  "undamped|--set contact.alpha=0"
  "frictionless|--set contact.friction=0"
  "sliding|--set contact.tangential=\"sliding\""
  "no_rotation|--set contact.rotation=false"
  "beds_380|--set particles.count=380"
  "prescribed|--set excitation.mode=\"prescribed\""
  "single|--set contact.precision=\"single\""
  "threads_2|--threads 2"
)
for v in "${variants[@]}"; do
  name="${v%%|*}"
  eval "args=(${v#*|})"
  "$bin" run "$root/cases/table1.json" "${short[@]}" "${args[@]}" --out "$out/$name" >"$out/$name.log" 2>&1 || { cat "$out/$name.log" >&2; exit 1; }
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[2], d['state_hash'], repr(d['energy_balance_error']), d['neighbor_rebuilds'])" \
    "$out/$name/result.json" "$name"
done

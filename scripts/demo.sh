#!/usr/bin/env bash
# The main job on a fresh machine: install, build, and reproduce the paper's Figure 6(b)
# (frames of the grains sloshing) and Figure 5(a) (frequency responses, preview fidelity),
# ending in out/reproduce/index.html with the paper's findings checked.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" granudamp  # the executable alone, not the tests
for figure in fig6b fig5a; do
  "$root/build/granudamp" reproduce "$figure" --out "$root/out/reproduce" "$@"
done
echo "demo: open $root/out/reproduce/index.html"

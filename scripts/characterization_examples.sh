#!/usr/bin/env bash
# The check of docs/characterization.md: Table 1's damper characterized (the 8 x 5 map and the
# 12 x 7 one), the coupled studies of Figure 5(a), 5(b) and the two-mode cantilever, each
# predicted from both maps beside its coupled curve; the plots copied to
# docs/img/characterization_*.png and prediction_*.png. Builds the executable first.
#   scripts/characterization_examples.sh [OUT]     (OUT: default out/characterization)
# About 15 minutes on 2 cores (the coupled studies are most of it).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/out/characterization}"
"$root/scripts/build.sh" granudamp >/dev/null
g="$root/build/granudamp"
img="$root/docs/img"
mkdir -p "$out" "$img"
for map in characterization characterization_fine characterization_vertical; do
  "$g" study "$root/cases/$map.json" --out "$out/$map"
done
cp "$out/characterization/characterization.png" "$img/characterization_mass.png"
cp "$out/characterization/characterization_effective_damping.png" "$img/characterization_damping.png"
cp "$out/characterization_vertical/characterization_vertical.png" "$img/characterization_vertical.png"
for structure in fig5a fig5b cantilever_response; do
  "$g" study "$root/cases/$structure.json" --out "$out/$structure"
  for map in characterization characterization_fine; do
    "$g" predict "$out/$map" "$root/cases/$structure.json" --out "$out/${structure}_$map" \
      --compare "$out/$structure"
  done
  cp "$out/${structure}_characterization_fine/$structure.png" "$img/prediction_$structure.png"
done
echo "characterization examples: $out; plots in docs/img/characterization_*.png, prediction_*.png"

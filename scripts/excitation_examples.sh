#!/usr/bin/env bash
# The examples of docs/excitations.md: one run or study of each drive beyond the paper's
# shaker, its plots copied to docs/img/excitations_*.png. Builds the executable first.
#   scripts/excitation_examples.sh [OUT]     (OUT: default out/excitations)
# About 5 minutes on 2 cores (261 s measured; the random runs are half of it).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/out/excitations}"
"$root/scripts/build.sh" granudamp >/dev/null
g="$root/build/granudamp"
img="$root/docs/img"
mkdir -p "$out" "$img"
# Vertical shaking: Table 1's damper along gravity, 9-14 Hz at preview.
"$g" study "$root/cases/vertical_response.json" --out "$out/vertical_response"
cp "$out/vertical_response/vertical_response.png" "$img/excitations_vertical.png"
# Free decay from 10 mm, 3 s, and decays from 2.5 to 10 mm.
"$g" run "$root/cases/free_decay.json" --out "$out/free_decay"
cp "$out/free_decay/decay.png" "$img/excitations_decay.png"
"$g" study "$root/cases/decay_sweep.json" --out "$out/decay_sweep"
cp "$out/decay_sweep/decay_sweep_decay.png" "$img/excitations_decay_sweep.png"
# A force on the mass: receptance.
"$g" study "$root/cases/force_response.json" --out "$out/force_response"
cp "$out/force_response/force_response.png" "$img/excitations_force.png"
# Random base acceleration over 5-30 Hz: one run's spectra, then the r.m.s. against the level.
"$g" run "$root/cases/random.json" --out "$out/random"
cp "$out/random/transfer.png" "$img/excitations_random_transfer.png"
cp "$out/random/spectra.png" "$img/excitations_random_psd.png"
"$g" study "$root/cases/random_levels.json" --out "$out/random_levels"
cp "$out/random_levels/random_levels.png" "$img/excitations_random_levels.png"
echo "excitation examples: $out; plots in docs/img/excitations_*.png"

#!/usr/bin/env bash
# Configures and builds granudamp (Release) into build/: everything, or only the targets
# named (scripts/demo.sh builds the granudamp executable alone).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# GRANUDAMP_CMAKE_ARGS: the -D options (default: the benchmark programs too; the quick suite,
# which runs none of them, leaves them to --long).
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release \
  ${GRANUDAMP_CMAKE_ARGS:--DGRANUDAMP_BUILD_BENCHMARKS=ON}
if [ $# -gt 0 ]; then
  cmake --build "$root/build" -j "$(nproc)" --target "$@"
else
  cmake --build "$root/build" -j "$(nproc)"
fi

#!/usr/bin/env bash
# The main job on a fresh machine: install, build, run the paper's Table-1 case.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"$root/build/granudamp" run "$root/cases/table1.json" --out "$root/out/table1" "$@"
echo "demo: result in $root/out/table1/result.json"

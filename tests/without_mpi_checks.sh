#!/usr/bin/env bash
# A granudamp built without MPI (GRANUDAMP_MPI=OFF) runs a study on threads, and refuses to
# start when an MPI launcher asks for more than one rank (it would run the study N times).
# scripts/sanitize.sh runs it on its build, which is configured without MPI.
# Usage: without_mpi_checks.sh GRANUDAMP_EXECUTABLE SOURCE_DIR
set -euo pipefail
exe=$1 source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cat > "$scratch/small.json" <<JSON
{ "kind": "frequency_response", "base": "$source_dir/cases/table1.json",
  "set": { "particles.count": 20, "time.settle": 0.1 },
  "x": { "key": "excitation.frequency", "values": [10.5, 11.5] },
  "steady_state": { "block_periods": 2, "max_time": 1.0 },
  "continuation": { "enabled": false } }
JSON
"$exe" study "$scratch/small.json" --jobs 2 --out "$scratch/threads"
test -s "$scratch/threads/report.json"

status=0
OMPI_COMM_WORLD_SIZE=3 "$exe" study "$scratch/small.json" --out "$scratch/ranks" \
  2> "$scratch/refused.txt" || status=$?
cat "$scratch/refused.txt"
test "$status" -eq 1
grep -q "built without MPI, but an MPI launcher started it on 3 ranks" "$scratch/refused.txt"
test ! -e "$scratch/ranks"
echo "without MPI: a study on threads, and an MPI launch refused"

#!/usr/bin/env bash
# The build without MPI (GRANUDAMP_MPI=OFF) builds, runs a study on threads, and refuses to
# start when an MPI launcher asks for more than one rank (it would run the study N times).
# Usage: build_without_mpi.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1 build_dir=$2
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGRANUDAMP_MPI=OFF \
  -DGRANUDAMP_BUILD_TESTS=OFF -DGRANUDAMP_BUILD_BENCHMARKS=OFF | tee "$build_dir.configure.log"
grep -q "granudamp: no MPI; studies run on threads" "$build_dir.configure.log"
cmake --build "$build_dir" --target granudamp -j 2

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cat > "$scratch/small.json" <<JSON
{ "kind": "frequency_response", "base": "$source_dir/cases/table1.json",
  "set": { "particles.count": 20, "time.settle": 0.1 },
  "x": { "key": "excitation.frequency", "values": [10.5, 11.5] },
  "steady_state": { "block_periods": 2, "max_time": 1.0 },
  "continuation": { "enabled": false } }
JSON
"$build_dir/granudamp" study "$scratch/small.json" --jobs 2 --out "$scratch/threads"
test -s "$scratch/threads/report.json"

status=0
OMPI_COMM_WORLD_SIZE=3 "$build_dir/granudamp" study "$scratch/small.json" --out "$scratch/ranks" \
  2> "$scratch/refused.txt" || status=$?
cat "$scratch/refused.txt"
test "$status" -eq 1
grep -q "built without MPI, but an MPI launcher started it on 3 ranks" "$scratch/refused.txt"
test ! -e "$scratch/ranks"
echo "build without MPI: fine"

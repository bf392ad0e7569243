#!/usr/bin/env bash
# Fuzzes the case and study loaders and --set parsing with libFuzzer, under AddressSanitizer
# and UndefinedBehaviorSanitizer (clang; Debian: clang, libclang-rt-14-dev):
#     scripts/fuzz.sh [RUNS] [JOBS]      (default 1000000 executions, 1 job)
# The mutations follow FUZZ_SEED (default 1), so that CI's run is the same run every time; set
# another seed to explore further. A unit may take 60 s: a study of thousands of points has
# every point's case resolved, 10-20 s under the sanitizers here, which is work, not a hang.
# Inputs that reach new code collect in build-fuzz/corpus; tests/fuzz/corpus is the seed
# corpus CI replays. A crash leaves crash-* in the current directory: add it to the seeds once
# fixed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGRANUDAMP_FUZZ=ON -DGRANUDAMP_MPI=OFF -DGRANUDAMP_BUILD_BENCHMARKS=OFF -DGRANUDAMP_PCH=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all"
cmake --build "$build" -j "$(nproc)" --target fuzz_loader
mkdir -p "$build/corpus"
"$build/tests/fuzz_loader" -runs="${1:-1000000}" -jobs="${2:-1}" -workers="${2:-1}" \
  -max_len=8192 -timeout=60 -dict="$root/tests/fuzz/loader.dict" -print_final_stats=1 -seed="${FUZZ_SEED:-1}" \
  "$build/corpus" "$root/tests/fuzz/corpus"

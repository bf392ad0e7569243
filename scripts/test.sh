#!/usr/bin/env bash
# Install, build and test. CI (.ci/run) runs both commands:
#   scripts/test.sh          the quick suite, under 10 minutes from a fresh clone on 2 cores:
#                            every label but `reproduce`, then the sanitizer pass on the unit
#                            and verification tests that exercise the step
#   scripts/test.sh --long   the slow checks the quick suite leaves out: `reproduce` (fig5a
#                            end to end, the report page in a browser), the sanitizer pass of
#                            everything, 1e5 fuzzing executions of the loaders
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ "${1:-}" = "--long" ]; then
  "$root/scripts/install-deps.sh" --long
  GRANUDAMP_CMAKE_ARGS=-DGRANUDAMP_BUILD_BENCHMARKS=ON "$root/scripts/build.sh"
  (cd "$root/build" && ctest --output-on-failure -j "$(nproc)" -L reproduce)
  "$root/scripts/sanitize.sh" --all
  "$root/scripts/fuzz.sh" 100000
else
  "$root/scripts/install-deps.sh" --tests
  # No test runs the Google Benchmark programs: --long builds them (they must still compile).
  GRANUDAMP_CMAKE_ARGS=-DGRANUDAMP_BUILD_BENCHMARKS=OFF "$root/scripts/build.sh"
  (cd "$root/build" && ctest --output-on-failure -j "$(nproc)" -LE reproduce)
  "$root/scripts/sanitize.sh"
fi

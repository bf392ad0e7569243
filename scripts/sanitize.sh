#!/usr/bin/env bash
# Builds tests with AddressSanitizer and UndefinedBehaviorSanitizer into build-sanitize/ and
# runs them; any report fails.
#   scripts/sanitize.sh          the unit and verification programs that exercise the step
#                                (contact law, lanes, neighbour list, energy, friction,
#                                impacts, checkpoints): the quick suite's pass
#   scripts/sanitize.sh --all    every unit and verification program, the long physics runs
#                                among them, the NaN cases of the stability suite, and the
#                                build without MPI (GRANUDAMP_MPI=OFF): its granudamp checked
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-sanitize"
all=false
[ "${1:-}" = "--all" ] && all=true
# -O1 -g1: what the sanitizers advise, and a build that fits in CI's time. Without precompiled
# headers and unity builds: a file that forgets an include fails here.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRANUDAMP_BUILD_BENCHMARKS=OFF \
  -DGRANUDAMP_MPI=OFF -DGRANUDAMP_PYTHON=OFF -DGRANUDAMP_PCH=OFF -DGRANUDAMP_UNITY=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
targets=(verify_impact verify_energy verify_friction unit_contact unit_lanes unit_neighbor
         unit_checkpoint)
if $all; then
  # Every unit and verification program (add new ones here) and stability_test, of which the
  # NaN cases run (float-cast-overflow: GCC's undefined leaves out the NaN-to-int conversion
  # they reach). unit_allocation is left out: it counts allocations by replacing malloc, which
  # ASan owns.
  targets+=(verify_primary verify_bed verify_drives unit_output_analysis unit_schema
            unit_study unit_drives report_test fuzz_replay stability_test granudamp)
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
# libOSMesa keeps what it allocates when it creates a context (report_test draws nothing, but
# links it); nothing else is suppressed.
printf 'leak:libOSMesa.so\n' > "$build/lsan.supp"
export LSAN_OPTIONS="suppressions=$build/lsan.supp" UBSAN_OPTIONS="print_stacktrace=1"
# Programs left unbuilt show as NOT_BUILT placeholders (and the corpus replay as not run).
# The quick pass also leaves the energy balance's convergence study (four runs at halved
# steps, 40 s under the sanitizers) to the Release build and --all.
skip='NOT_BUILT'
$all || skip='NOT_BUILT|^fuzz_corpus_replay$|ConvergesAtSecondOrder'
(cd "$build" && ctest --output-on-failure -j "$(nproc)" -L 'unit|verification' -E "$skip")
if $all; then
  (cd "$build" && ctest --output-on-failure -R '^NonFinite\.')
  "$root/tests/without_mpi_checks.sh" "$build/granudamp" "$root"
fi

#pragma once
// The service of `granudamp bench`: both fidelity ladders run (study/bench_ladders) and
// reported (report/bench_report).
#include "bench_ladders.hpp"

namespace granudamp {

// options.jobs resolved; an empty sceneCase or responseStudy: cases/bench_scene.json,
// cases/bench_response.json. Every rung is checked before options.outDir is prepared and
// anything written. The exit code: 0, or 1 when a run or a plot failed.
int runBenchInto(BenchOptions options);

}  // namespace granudamp

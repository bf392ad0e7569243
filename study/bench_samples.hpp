#pragma once
// One seed of one rung, run or read from the bench's caches (DIR/scene, DIR/response): the
// samples the ladders pool.
#include "bench_ladders.hpp"

namespace granudamp {

// The scene run of `loaded` (its window's r.m.s. and interval), cached by its resolved case.
BenchSample runSceneSample(const BenchOptions& options, const LoadedCase& loaded, int seed);
// The response study `plan` on one job (each point's r.m.s.); x gets the points' x values.
BenchSample runResponseSample(const BenchOptions& options, const StudyPlan& plan, int seed,
                              std::vector<double>& x);

}  // namespace granudamp

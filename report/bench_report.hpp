#pragma once
// What a person reads of `granudamp bench`: DIR/bench.json (every rung's samples, error and
// spread, the cheapest settings within 1% and 5%), DIR/bench_scene.png and
// DIR/bench_response.png (time against error, log-log, with the Pareto front), and the table
// on standard output. The runs themselves are study/bench_ladders'.
#include <nlohmann/json.hpp>

#include "bench_ladders.hpp"

namespace granudamp {

// Runs both ladders (reusing what DIR holds), writes bench.json and the PNGs; returns the
// exit status (0, or 1 when a run or a plot failed).
int runBench(const BenchPlan& plan);

nlohmann::json ladderJson(const BenchLadder& ladder);

}  // namespace granudamp

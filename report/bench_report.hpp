#pragma once
// What a person reads of `granudamp bench`: DIR/bench.json (every rung's samples, error and
// spread, the cheapest settings within 1% and 5%), DIR/bench_scene.png and
// DIR/bench_response.png (time against error, log-log, with the Pareto front), and the table
// on standard output. The runs themselves are study/bench_ladders' (app/service/bench_service
// starts them).
#include <nlohmann/json.hpp>

#include "bench_ladders.hpp"

namespace granudamp {

// Prints both ladders' tables, writes bench.json and the PNGs; returns the exit status (0, or
// 1 when a run or a plot failed).
int reportBench(const BenchPlan& plan, const BenchLadders& ladders);

nlohmann::json ladderJson(const BenchLadder& ladder);

}  // namespace granudamp

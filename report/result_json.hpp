#pragma once
// result.json of `granudamp run`: the contract's keys plus the energy ledger, the active
// terms and the stage timings (see docs/results.md).
#include <nlohmann/json.hpp>
#include <string>

#include "case_loader.hpp"
#include "simulation.hpp"

namespace granudamp {

nlohmann::json runResultToJson(const RunResult& result, const LoadedCase& loaded);

}  // namespace granudamp

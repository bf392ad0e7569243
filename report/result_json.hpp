#pragma once
// result.json of `granudamp run`: the contract's keys plus the energy ledger, the active
// terms and the stage timings (see docs/results.md).
#include <nlohmann/json.hpp>
#include <string>

#include "case_loader.hpp"
#include "simulation.hpp"

namespace granudamp {

nlohmann::json runResultToJson(const RunResult& result, const LoadedCase& loaded);

// Writes to a temporary file beside `path`, then renames it over `path`, so a reader (or a
// killed run) never sees a half-written file. Throws std::runtime_error on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace granudamp

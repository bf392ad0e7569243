#pragma once
// The cache keys of a study's points and what a point's starts run with: a point file is
// reused only under the key of everything its result depends on.
#include <nlohmann/json.hpp>
#include <string>

#include "case_loader.hpp"
#include "steady_state.hpp"
#include "study_plan.hpp"

namespace granudamp {

// A 16-hex-digit FNV-1a hash of a JSON value with the code version added (cache file names).
std::string contentKey(const nlohmann::json& identity);
// The starts a point pools: the study's, or one for a scene without particles, which is
// deterministic (any mode): more starts would repeat one run and narrow its interval falsely.
int independentStarts(const StudyPlan& plan, const LoadedCase& point);
// The steady-state settings one start runs with: with S starts pooled, each stops at
// precision * sqrt(S), so the pooled interval is about the precision asked for.
SteadyStateSettings perStartSettings(const SteadyStateSettings& study, int starts);
// A 16-hex-digit FNV-1a hash of everything a point's result depends on.
std::string pointKey(const nlohmann::json& resolvedCase, const SteadyStateSettings& settings,
                     const std::string& startKey);
// A hash of everything the points of a study depend on (ranks check that they read the same).
std::string studyFingerprint(const StudyPlan& plan);

}  // namespace granudamp

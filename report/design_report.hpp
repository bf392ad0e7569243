#pragma once
// design.json of `granudamp design`: every evaluation, the best design with its interval, the
// surrogate along each variable through the best design, the budget used.
#include <nlohmann/json.hpp>

#include "design_plan.hpp"

namespace granudamp {

nlohmann::json designReportJson(const DesignPlan& plan, const DesignOutcome& outcome);

}  // namespace granudamp

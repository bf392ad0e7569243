#pragma once
// DIR/index.html of `granudamp design`: the best design's frequency response beside the
// runner-up designs', the objective against each variable with the surrogate and its band,
// the equivalent damping ratio, and the table of evaluations (PNG plots through gnuplot).
#include <nlohmann/json.hpp>
#include <string>

#include "design_plan.hpp"

namespace granudamp {

// Writes the page and its plots into `dir`; `report` is designReportJson's. Returns the
// page's path; a missing gnuplot leaves the page without plots and says so on it.
std::string writeDesignPage(const DesignPlan& plan, const DesignOutcome& outcome,
                            const nlohmann::json& report, const std::string& dir);

}  // namespace granudamp

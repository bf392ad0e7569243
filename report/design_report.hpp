#pragma once
// design.json of `granudamp design`: every evaluation, the best design with its interval, the
// surrogate along each variable through the best design, the budget used.
#include <nlohmann/json.hpp>

#include "design_plan.hpp"

namespace granudamp {

nlohmann::json designReportJson(const DesignPlan& plan, const DesignOutcome& outcome);

// The damping ratio of the primary system alone (eq. 1 without particles) whose resonance
// peak of the absolute displacement's r.m.s. is `peakRms` (m) under base amplitude `amplitude`
// (m): the damper's effect as an equivalent viscous damping. NaN when no damping ratio gives
// it (a peak at or below the support's own r.m.s.).
double equivalentDampingRatio(double peakRms, double amplitude);

}  // namespace granudamp

#include "study_plan.hpp"

namespace granudamp {

std::string curveLabel(const StudyPlan& plan, int curve, SweepDirection d) {
  std::string label = plan.curves[curve].label;
  if (plan.directions.size() > 1) label += std::string(" (") + directionName(d) + ")";
  return label;
}

}  // namespace granudamp

#pragma once
// A study's plan (read by loader/study_loader) as the study's runs and reports name it.
#include <string>

#include "study_loader.hpp"

namespace granudamp {

// A curve's label, with " (up)" or " (down)" when the study sweeps both ways.
std::string curveLabel(const StudyPlan& plan, int curve, SweepDirection d);

}  // namespace granudamp

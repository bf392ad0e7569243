#pragma once
// report.json and points.csv of a study (keys in docs/studies.md; the contract's in
// shared/interface.md).
#include <nlohmann/json.hpp>
#include <string>

#include "curve_series.hpp"
#include "study_plan.hpp"
#include "study_plots.hpp"
#include "study_runner.hpp"

namespace granudamp {

// Every point with its swept values under their dotted paths, and every curve as plotted
// (with the names of the PNGs that show it).
nlohmann::json studyReportJson(const StudyPlan& plan, const StudyOutcome& outcome,
                               const std::vector<CurveSeries>& series, const StudyPlots& plots);

// One row per point: curve, direction, role, the swept keys, then the measured values.
std::string studyPointsCsv(const StudyPlan& plan, const StudyOutcome& outcome);

// This machine, for the record: host name, cores, processor model.
nlohmann::json machineJson();

}  // namespace granudamp

#pragma once
// The service of `granudamp study`, of each study of `reproduce` and of granudamp.study: a
// study into a directory, what it found returned typed.
#include <nlohmann/json.hpp>
#include <string>

#include "curve_series.hpp"
#include "study_outcome.hpp"
#include "study_plan.hpp"
#include "study_plots.hpp"
#include "study_ranks.hpp"
#include "study_runner.hpp"

namespace granudamp {

// --jobs: the threads a rank runs on (0: the ranks' default).
int jobsOrDefault(const Ranks& ranks, int jobs);

// The options of a study into outDir on `jobs` threads (0: the ranks' default), its progress
// drawn as a bar on a terminal.
StudyOptions studyOptions(const Ranks& ranks, const std::string& outDir, int jobs);

struct StudyRecord {
  StudyOutcome outcome;
  std::vector<CurveSeries> curves;  // built once, for the plots and the report
  StudyPlots plots;
  std::string plotProblem;  // why there are no plots; empty: drawn
  nlohmann::json report;    // report.json's content
  std::string reportPath;
};

// A loaded study into options.outDir (prepared): points, plots, report.json, points.csv. With
// options.ranks, this is rank 0 of an MPI job whose other ranks run runStudyWorker. The report
// is written even when plotting fails: the points are what took the time. Prints nothing but
// the study's progress. The plots draw each curve in its style of `styles` (curveStyles).
StudyRecord runStudyInto(const StudyPlan& plan, const std::string& stem,
                         const StudyOptions& options, const CurveStyles& styles);

// 0; 1 when a point failed or the plots could not be drawn; 128 + the signal that stopped it.
int studyExitCode(const StudyRecord& study);

}  // namespace granudamp

#include "study_service.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "exit_codes.hpp"
#include "file_io.hpp"
#include "plot.hpp"
#include "study_report.hpp"

namespace granudamp {

namespace fs = std::filesystem;

int jobsOrDefault(const Ranks& ranks, int jobs) { return jobs > 0 ? jobs : ranks.defaultThreads(); }

StudyOptions studyOptions(const Ranks& ranks, const std::string& outDir, int jobs) {
  StudyOptions options;
  options.outDir = outDir;
  options.jobs = jobsOrDefault(ranks, jobs);
  options.progressBar = isatty(STDERR_FILENO) != 0;
  if (const char* stop = std::getenv("GRANUDAMP_TEST_STOP_AFTER_RUNS")) {
    options.stopAfterRuns = std::atol(stop);
  }
  return options;
}

StudyRecord runStudyInto(const StudyPlan& plan, const std::string& stem,
                         const StudyOptions& options, const CurveStyles& styles) {
  StudyRecord study;
  study.outcome = runStudy(plan, options);
  study.curves = curveSeries(plan, study.outcome);
  const fs::path dir(options.outDir);
  try {
    study.plots = renderStudyPlots(plan, study.outcome, study.curves, options.outDir, stem,
                                   styles);
  } catch (const PlotError& e) {
    study.plotProblem = e.what();
  }
  study.report = studyReportJson(plan, study.outcome, study.curves, study.plots);
  study.reportPath = (dir / "report.json").string();
  writeFileAtomically(study.reportPath, study.report.dump(1) + "\n");
  writeFileAtomically((dir / "points.csv").string(), studyPointsCsv(plan, study.outcome));
  return study;
}

int studyExitCode(const StudyRecord& study) {
  if (study.outcome.stoppedBy != 0) return exitCodeForSignal(study.outcome.stoppedBy);
  return study.outcome.failures.empty() && study.plotProblem.empty() ? kExitSuccess
                                                                      : kExitFailure;
}

}  // namespace granudamp

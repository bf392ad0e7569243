// `granudamp study STUDY --out DIR`: a parameter study, on threads or over MPI ranks.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "exit_codes.hpp"
#include "output_directory.hpp"
#include "study_service.hpp"
#include "study_start.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace fs = std::filesystem;

namespace {

struct StudyArguments {
  std::string studyPath, outDir;
  std::vector<std::string> overrides;
  int jobs = 0;
};

// "time: settling 4%, warm-up 31%, measured 55%, other 10% of 178 core-seconds".
std::string timeSplitLine(const StudyTimeSplit& t) {
  const auto share = [&t](double part) {
    return formatFixed(t.cores > 0.0 ? 100.0 * part / t.cores : 0.0, 0) + "%";
  };
  return "time: settling " + share(t.settle) + ", warm-up " + share(t.warmup) + ", measured " +
         share(t.measured) + ", other " + share(t.other()) + " of " + formatValue(t.cores, 3) +
         " core-seconds";
}

void printSummary(const StudyPlan& plan, const StudyRecord& study) {
  const StudyOutcome& outcome = study.outcome;
  int converged = 0, multistable = 0;
  for (const StudyPointRecord& r : outcome.points) {
    converged += r.outcome.converged;
    multistable += r.outcome.multistable;
  }
  // Runs count starts: a point of two starts is two runs.
  std::printf("%zu points (%d run, %d cached), %d precise to %s%%, %d multistable, %zu failed, "
              "in %.1f s; wrote %s\n",
              outcome.points.size(), outcome.ran, outcome.reused, converged,
              formatValue(100.0 * plan.steadyState.precision, 3).c_str(), multistable,
              outcome.failures.size(), outcome.wallSeconds, study.reportPath.c_str());
  if (plan.kind == StudyKind::PeakOverFrequency) {
    std::printf("%zu peaks, %d placed by the intervals more widely than the search's bracket "
                "(points the intervals cannot tell from the maximum lie outside it)\n",
                outcome.peaks.size(), widenedPeaks(outcome));
  }
  // A frequency response's refined peaks, a line a curve.
  for (const StudyPeak& p : outcome.peaks) {
    if (plan.kind == StudyKind::PeakOverFrequency || !p.found) continue;
    std::printf("peak of '%s': %s Hz [%s, %s], r.m.s. %s mm [%s, %s]\n",
                curveLabel(plan, p.curve, p.direction).c_str(), formatFixed(p.frequency, 3).c_str(),
                formatFixed(p.frequencyLow, 3).c_str(), formatFixed(p.frequencyHigh, 3).c_str(),
                formatValue(1e3 * p.rms.value, 4).c_str(), formatValue(1e3 * p.rms.low, 4).c_str(),
                formatValue(1e3 * p.rms.high, 4).c_str());
  }
}

// The load balance: each rank's threads' time in jobs over the wall time.
void printRanksBusy(const StudyOutcome& outcome) {
  std::cerr << "ranks busy:";
  for (const RankLoad& r : outcome.ranks) {
    std::fprintf(stderr, " %d: %.0f%% (%d jobs)", r.rank,
                 100.0 * r.busySeconds / (r.threads * outcome.wallSeconds), r.jobs);
  }
  std::cerr << "\n";
}

void printProblems(const StudyRecord& study, const std::string& outDir) {
  for (const std::string& line : study.outcome.failures) {
    std::cerr << "failed point: " << line << "\n";
  }
  if (!study.plotProblem.empty()) std::cerr << "granudamp: no plots: " << study.plotProblem << "\n";
  if (study.outcome.stoppedBy != 0) {
    std::cerr << "granudamp: stopped by signal " << study.outcome.stoppedBy
              << ": the report holds the points done (summary.complete false); the points in "
                 "flight are checkpointed in "
              << (fs::path(outDir) / "points").string() << ": the same command resumes them\n";
  }
}

int studyVerb(const Ranks& ranks, const StudyArguments& a) {
  const StudyOptions options = studyOptions(ranks, a.outDir, a.jobs);
  const std::string stem = fs::path(a.studyPath).stem().string();
  if (ranks.size() > 1) {
    return runStudyOnEveryRank(
        ranks, StudyStart{a.studyPath, a.overrides, options, [&] { prepareOutputDirectory(a.outDir); },
                          [&](const StudyPlan& plan, const StudyOptions& primary) {
                            return studyAndPrint(plan, stem, primary, curveStyles({plan}));
                          }});
  }
  const StudyPlan plan = loadStudy(a.studyPath, a.overrides);
  prepareOutputDirectory(a.outDir);
  return studyAndPrint(plan, stem, options, curveStyles({plan}));
}

}  // namespace

int studyAndPrint(const StudyPlan& plan, const std::string& stem, const StudyOptions& options,
                  const CurveStyles& styles) {
  std::cerr << "granudamp study " << stem << ": " << plan.curves.size() << " curves, "
            << plan.xValues.size() << " values of " << plan.xKey << ", fidelity "
            << plan.fidelity << ", ";
  if (options.ranks) std::cerr << options.ranks->size() << " ranks x ";
  std::cerr << options.jobs << " jobs\n";
  const StudyRecord study = runStudyInto(plan, stem, options, styles);
  std::cerr << timeSplitLine(study.outcome.time) << "\n";  // the progress log's last line
  printSummary(plan, study);
  if (options.ranks) printRanksBusy(study.outcome);
  printProblems(study, options.outDir);
  return studyExitCode(study);
}

Verb addStudyVerb(CLI::App& app, const Ranks& ranks) {
  const auto a = std::make_shared<StudyArguments>();
  CLI::App* study = app.add_subcommand("study", "a parameter study; writes DIR/report.json");
  study->add_option("CASE", a->studyPath, "case or study file (JSON)")->required();
  addOverrides(study, a->overrides);
  study->add_option("--out", a->outDir, "output directory (finished points there are reused)")
      ->required();
  addJobs(study, a->jobs, "points run at once (default: all cores)");
  return {study, [a, &ranks] { return studyVerb(ranks, *a); }, true};
}

}  // namespace granudamp

#include "verbs.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench_report.hpp"
#include "case_loader.hpp"
#include "checkpoint_file.hpp"
#include "claims.hpp"
#include "design_plan.hpp"
#include "design_page.hpp"
#include "design_report.hpp"
#include "file_io.hpp"
#include "reproduction_page.hpp"
#include "result_json.hpp"
#include "run_driver.hpp"
#include "simulation.hpp"
#include "stop_signals.hpp"
#include "study_plan.hpp"
#include "study_report.hpp"
#include "study_runner.hpp"
#include "study_start.hpp"
#include "timeseries_file.hpp"
#include "trajectory_file.hpp"
#include "trajectory_renderer.hpp"

namespace granudamp {

namespace fs = std::filesystem;

namespace {

void printRenderSummary(const RenderSummary& s, const std::string& dir) {
  std::printf("rendered %d frames into %s: %.1f frames/s end to end (%.1f ms draw, %.1f ms "
              "encode per frame, overlapped)%s%s\n",
              s.frames, dir.c_str(), s.frames / s.wallSeconds, 1e3 * s.renderSeconds / s.frames,
              1e3 * s.encodeSeconds / s.frames, s.contactSheet.empty() ? "" : "; ",
              s.contactSheet.c_str());
  if (s.video) {
    const double seconds = static_cast<double>(s.frames) / kVideoFramesPerSecond;
    std::printf("video %s: %.2f MB for %.1f s (%.2f MB a second of video), %s: %.2f MB; "
                "%.1f s encoding after the last frame\n",
                s.video->video.c_str(), 1e-6 * static_cast<double>(s.video->videoBytes), seconds,
                1e-6 * static_cast<double>(s.video->videoBytes) / seconds,
                s.video->animation.c_str(), 1e-6 * static_cast<double>(s.video->animationBytes),
                s.video->encodeSeconds);
  }
}

// strict: a warning is a failure (exit 1), after everything is written.
int executeRun(const LoadedCase& loaded, const std::string& outDir, bool strict,
               bool resume = false) {
  const Scene& scene = loaded.scene;
  std::cerr << "granudamp run: " << loaded.derived.particleCount << " particles, step "
            << scene.time.step << " s, settle " << scene.time.settle << " s + excite "
            << scene.time.duration << " s" << (resume ? ", resumed from its checkpoint" : "")
            << "\n";
  RunRecord run;
  try {
    run = runCaseInto(loaded, outDir, resume);
  } catch (const RunStopped& e) {
    std::cerr << "granudamp: stopped by signal " << StopSignals::signal() << " (" << e.what()
              << "); " << (fs::path(outDir) / "checkpoint.bin").string()
              << " holds the run: the same command with --resume continues it\n";
    return StopSignals::exitCode();
  }
  const RunResult& result = run.result;
  std::printf("rms_displacement %.6g m, max %.6g m, power_input %.4g W\n",
              result.rmsDisplacement, result.maxDisplacement, result.powerInput);
  std::printf("energy_balance_error %.2e, max_overlap_ratio %.4f, particles_outside %d\n",
              result.balance.relativeError, result.maxOverlapRatio, result.particlesOutside);
  std::printf("%ld steps in %.2f s, %.3g particle-steps/s; wrote %s\n",
              result.settleSteps + result.excitedSteps, result.wallSeconds,
              result.particleStepsPerSecond, run.resultPath.c_str());
  if (run.render) printRenderSummary(*run.render, (fs::path(outDir) / "frames").string());
  const nlohmann::json& warnings = run.json["warnings"];
  for (const nlohmann::json& w : warnings) {
    std::cerr << "warning: " << w["code"].get<std::string>() << ": "
              << w["message"].get<std::string>() << "\n";
  }
  return strict && !warnings.empty() ? kExitFailure : 0;
}

int defaultJobs(const Ranks& ranks, int jobs) { return jobs > 0 ? jobs : ranks.defaultThreads(); }

StudyOptions studyOptions(const Ranks& ranks, const std::string& outDir, int jobs) {
  StudyOptions options;
  options.outDir = outDir;
  options.jobs = defaultJobs(ranks, jobs);
  options.progressBar = isatty(STDERR_FILENO) != 0;
  if (const char* stop = std::getenv("GRANUDAMP_TEST_STOP_AFTER_RUNS")) {
    options.stopAfterRuns = std::atol(stop);
  }
  return options;
}

}  // namespace

namespace {

// "time: settling 4%, warm-up 31%, measured 55%, other 10% of 178 core-seconds".
std::string timeSplitLine(const StudyTimeSplit& t) {
  const auto share = [&t](double part) {
    return formatFixed(t.cores > 0.0 ? 100.0 * part / t.cores : 0.0, 0) + "%";
  };
  return "time: settling " + share(t.settle) + ", warm-up " + share(t.warmup) + ", measured " +
         share(t.measured) + ", other " + share(t.other()) + " of " + formatValue(t.cores, 3) +
         " core-seconds";
}

}  // namespace

// A loaded study into outDir (already prepared): points, plots, report.json, points.csv.
// With options.ranks, this is rank 0 of an MPI job whose other ranks run runStudyWorker.
int executeStudy(const StudyPlan& plan, const std::string& stem, const StudyOptions& options) {
  const std::string& outDir = options.outDir;
  std::cerr << "granudamp study " << stem << ": " << plan.curves.size() << " curves, "
            << plan.xValues.size() << " values of " << plan.xKey << ", fidelity "
            << plan.fidelity << ", ";
  if (options.ranks) std::cerr << options.ranks->size() << " ranks x ";
  std::cerr << options.jobs << " jobs\n";
  const StudyOutcome outcome = runStudy(plan, options);
  std::cerr << timeSplitLine(outcome.time) << "\n";  // the progress log's last line
  const fs::path dir(outDir);
  // The report is written even when plotting fails: the points are what took the time.
  const std::vector<CurveSeries> curves = curveSeries(plan, outcome);
  StudyPlots plots;
  std::string plotProblem;
  try {
    plots = renderStudyPlots(plan, curves, outDir, stem);
  } catch (const PlotError& e) {
    plotProblem = e.what();
  }
  writeFileAtomically((dir / "report.json").string(),
                      studyReportJson(plan, outcome, curves, plots).dump(1) + "\n");
  writeFileAtomically((dir / "points.csv").string(), studyPointsCsv(plan, outcome));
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
              outcome.failures.size(), outcome.wallSeconds, (dir / "report.json").c_str());
  if (!outcome.peaks.empty()) {
    std::printf("%zu peaks, %d placed by the intervals more widely than the search's bracket "
                "(points the intervals cannot tell from the maximum lie outside it)\n",
                outcome.peaks.size(), widenedPeaks(outcome));
  }
  if (options.ranks) {  // the load balance: each rank's threads' time in jobs over the wall time
    std::cerr << "ranks busy:";
    for (const RankLoad& r : outcome.ranks) {
      std::fprintf(stderr, " %d: %.0f%% (%d jobs)", r.rank,
                   100.0 * r.busySeconds / (r.threads * outcome.wallSeconds), r.jobs);
    }
    std::cerr << "\n";
  }
  for (const std::string& line : outcome.failures) std::cerr << "failed point: " << line << "\n";
  if (!plotProblem.empty()) std::cerr << "granudamp: no plots: " << plotProblem << "\n";
  if (outcome.stoppedBy != 0) {
    std::cerr << "granudamp: stopped by signal " << outcome.stoppedBy
              << ": the report holds the points done (summary.complete false); the points in "
                 "flight are checkpointed in "
              << (dir / "points").string() << ": the same command resumes them\n";
    return 128 + outcome.stoppedBy;
  }
  return outcome.failures.empty() && plotProblem.empty() ? 0 : kExitFailure;
}

namespace {

std::string casesDirectory() {
  const char* custom = std::getenv("GRANUDAMP_CASES");
  return custom ? custom : GRANUDAMP_CASES_DIR;
}

}  // namespace

// Creates DIR if needed and proves it writable, before any work starts.
void prepareOutputDirectory(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw BadInput("--out " + dir + ": cannot create the directory" +
                   (error ? ": " + error.message() : ""));
  }
  const fs::path probe = fs::path(dir) / ".granudamp-write-test";
  std::ofstream(probe).put('x');
  const bool writable = fs::exists(probe);
  fs::remove(probe, error);
  if (!writable) throw BadInput("--out " + dir + ": the directory is not writable");
}

namespace {

// What a run's checkpoint belongs to: its resolved case (the code is checked beside it).
std::string runCaseKey(const LoadedCase& loaded) {
  return contentKey({{"run", loaded.resolved}});
}

}  // namespace

RunRecord runCaseInto(const LoadedCase& loaded, const std::string& outDir, bool resume) {
  const Scene& scene = loaded.scene;
  RunRecord run;
  const bool writing = !outDir.empty();
  const std::string checkpointPath = (fs::path(outDir) / "checkpoint.bin").string();
  std::optional<CheckpointFile> from;
  if (resume) from = readCheckpointFor(checkpointPath, runCaseKey(loaded));
  const auto position = [&from](const char* file) { return from->outputs.at(file); };
  std::optional<TimeSeriesWriter> series;
  SeriesRecorder sampler;
  if (loaded.output.seriesInterval > 0.0 && writing) {
    if (from) {
      series.emplace(outDir, position("timeseries"));
    } else {
      series.emplace(outDir);
    }
    sampler.interval = std::max(1L, std::lround(loaded.output.seriesInterval / scene.time.step));
    sampler.sample = [&series](const World& world) { series->append(world); };
  }
  std::optional<TrajectoryWriter> trajectory;
  FrameRecorder recorder;
  if (loaded.output.trajectory && writing) {
    if (from) {
      trajectory.emplace(outDir, scene, position("trajectory"));
    } else {
      trajectory.emplace(outDir, scene);
    }
    recorder = FrameRecorder{frameSteps(scene, loaded.output.frameInterval, loaded.output.span),
                             [&trajectory](const World& world) { trajectory->append(world); }};
  }
  RunCheckpoints checkpoints;
  if (writing) {
    if (!from) fs::remove(checkpointPath);  // an earlier run's is not this one's
    checkpoints.intervalSteps = checkpointIntervalSteps(loaded);
    checkpoints.stop = &StopSignals::requested();
    checkpoints.write = [&](const std::vector<unsigned char>& state) {
      CheckpointFile file{checkpointCode(), runCaseKey(loaded), nlohmann::json::object(), state};
      if (series) file.outputs["timeseries"] = series->position();
      if (trajectory) file.outputs["trajectory"] = trajectory->position();
      writeCheckpoint(checkpointPath, file);
    };
    if (from) checkpoints.resume = from->runState;
  }
  try {
    run.result = runSimulation(scene, trajectory ? &recorder : nullptr, series ? &sampler : nullptr,
                               writing ? &checkpoints : nullptr);
  } catch (const std::invalid_argument& e) {  // the checkpoint's state is not this scene's
    if (!from) throw;
    throw CheckpointError(checkpointPath + ": " + e.what() + "; run again without --resume");
  }
  if (trajectory) trajectory->finish();
  run.json = runResultToJson(run.result, loaded);
  if (!writing) return run;
  run.resultPath = (fs::path(outDir) / "result.json").string();
  writeFileAtomically(run.resultPath, run.json.dump(2) + "\n");
  fs::remove(checkpointPath);  // the run is whole: result.json is what it was for
  if (loaded.output.render) {
    run.render = renderTrajectory(outDir, (fs::path(outDir) / "frames").string(),
                                  loaded.output.rendering);
  }
  return run;
}

// From this many particles a run uses every core by default: below it, a step is too short
// (under ~0.2 ms) for a team's two barriers a stage to pay.
constexpr int kThreadedRunMinimum = 4000;

int runCommand(const std::string& casePath, const std::string& outDir,
               const std::vector<std::string>& overrides, int threads, bool strict,
               bool resume) {
  LoadedCase loaded = loadCase(casePath, overrides);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  loaded.scene.threads =
      threads > 0 ? threads : (loaded.derived.particleCount >= kThreadedRunMinimum ? cores : 1);
  prepareOutputDirectory(outDir);
  const StopSignals stop;
  return executeRun(loaded, outDir, strict, resume);
}

int validateCommand(const std::string& casePath, const std::vector<std::string>& overrides) {
  const nlohmann::json document = readJsonFile(casePath);
  if (isDesignDocument(document)) {
    const DesignPlan plan = loadDesign(casePath, overrides);
    std::cout << plan.resolved.dump(2) << "\n";
    std::cerr << casePath << ": valid design of " << plan.axes.size() << " variables\n";
    return 0;
  }
  if (isStudyDocument(document)) {
    const StudyPlan plan = resolveStudy(document, casePath,
                                        fs::path(casePath).parent_path().string(), overrides);
    std::cout << plan.resolved.dump(2) << "\n";
    std::cerr << casePath << ": valid study of " << plan.curves.size() << " curves\n";
    return 0;
  }
  const LoadedCase loaded = loadCase(casePath, overrides);
  std::cout << loaded.resolved.dump(2) << "\n";
  std::cerr << casePath << ": valid; derived " << derivedToJson(loaded.derived).dump() << "\n";
  return 0;
}

int renderCommand(const std::string& runDir, const std::string& outDir,
                  const RenderSettings& settings) {
  readTrajectory(runDir, false);  // the index is sound before anything is written
  prepareOutputDirectory(outDir);
  printRenderSummary(renderTrajectory(runDir, outDir, settings), outDir);
  return 0;
}

int studyCommand(const Ranks& ranks, const std::string& studyPath, const std::string& outDir,
                 const std::vector<std::string>& overrides, int jobs) {
  const StudyOptions options = studyOptions(ranks, outDir, jobs);
  const std::string stem = fs::path(studyPath).stem().string();
  if (ranks.size() > 1) {
    return runStudyOnEveryRank(
        ranks, StudyStart{studyPath, overrides, options, [&] { prepareOutputDirectory(outDir); },
                          [&](const StudyPlan& plan, const StudyOptions& primary) {
                            return executeStudy(plan, stem, primary);
                          }});
  }
  const StudyPlan plan = loadStudy(studyPath, overrides);
  prepareOutputDirectory(outDir);
  return executeStudy(plan, stem, options);
}

int designCommand(const Ranks& ranks, const std::string& designPath, const std::string& outDir,
                  const std::vector<std::string>& overrides, int jobs) {
  const StudyOptions options = studyOptions(ranks, outDir, jobs);
  const DesignPlan plan = loadDesign(designPath, overrides);
  prepareOutputDirectory(outDir);
  std::string budget;
  if (plan.budgetPoints > 0) budget = std::to_string(plan.budgetPoints) + " points";
  if (plan.budgetCoreSeconds > 0.0) {
    budget += (budget.empty() ? "" : " and ") + formatValue(plan.budgetCoreSeconds, 4) + " core-seconds";
  }
  std::cerr << "granudamp design " << fs::path(designPath).stem().string() << ": "
            << plan.axes.size() << " variables, budget " << budget << ", " << options.jobs
            << " jobs\n";
  const fs::path report = fs::path(outDir) / "design.json";
  const StopSignals stop;
  DesignOutcome outcome;
  try {
    outcome = runDesign(plan, options, [&](const DesignOutcome& so_far) {
    writeFileAtomically(report.string(), designReportJson(plan, so_far).dump(1) + "\n");
    const DesignEvaluation& e = so_far.evaluations.back();
    std::fprintf(stderr, "design %zu: %s: peak %s m [%s, %s] at %.3f Hz (%d points, %d runs cached)\n",
                 so_far.evaluations.size(), e.settings.dump().c_str(),
                 formatValue(e.peak.rms.value, 4).c_str(), formatValue(e.peak.rms.low, 4).c_str(),
                 formatValue(e.peak.rms.high, 4).c_str(), e.peak.frequency, e.points, e.reused);
    });
  } catch (const RunStopped& e) {
    std::cerr << "granudamp: stopped by signal " << StopSignals::signal() << " (" << e.what()
              << "); " << report.string() << " holds the designs done, and the same command "
              << "resumes the search, its points in flight from their checkpoints\n";
    return StopSignals::exitCode();
  }
  const nlohmann::json j = designReportJson(plan, outcome);
  writeFileAtomically(report.string(), j.dump(1) + "\n");
  writeDesignPage(plan, outcome, j, outDir);
  if (j.contains("best")) {
    std::printf("best of %zu designs: %s; %d points (%d runs simulated, %d cached); stopped: %s; "
                "wrote %s\n",
                outcome.evaluations.size(), j["best"].dump().c_str(), outcome.points, outcome.ran,
                outcome.reused, j["stopped"].get<std::string>().c_str(), report.c_str());
  }
  for (const std::string& line : outcome.failures) std::cerr << "failed point: " << line << "\n";
  return outcome.failures.empty() ? 0 : kExitFailure;
}

int reproduceCommand(const Ranks& ranks, const std::string& figure, const std::string& outDir,
                     const std::vector<std::string>& overrides, int jobs) {
  std::vector<const PaperFigure*> figures;
  for (const PaperFigure& f : paperFigures()) {
    if (figure == "all" || figure == f.name) figures.push_back(&f);
  }
  if (figures.empty()) {
    std::string names;
    for (const PaperFigure& f : paperFigures()) names += std::string(" ") + f.name;
    throw BadInput("reproduce: unknown figure '" + figure + "'; one of" + names + " or all");
  }
  // Study keys (fidelity, steady_state...) concern the studies; case keys apply to all.
  std::vector<std::string> caseOverrides;
  for (const std::string& o : overrides) {
    if (!isStudyKey(o.substr(0, o.find('=')))) caseOverrides.push_back(o);
  }
  // Everything is loaded before anything is written.
  std::vector<StudyPlan> plans;
  std::vector<LoadedCase> runs;
  for (const PaperFigure* f : figures) {
    const std::string file = (fs::path(casesDirectory()) / (std::string(f->name) + ".json")).string();
    if (f->study) {
      plans.push_back(loadStudy(file, overrides));
    } else {
      runs.push_back(loadCase(file, caseOverrides));
    }
  }
  prepareOutputDirectory(outDir);
  int status = 0;
  std::size_t nextPlan = 0, nextRun = 0;
  const StopSignals stop;
  for (const PaperFigure* f : figures) {
    if (StopSignals::requested()) {  // the page says what is done; the rerun does the rest
      status = StopSignals::exitCode();
      break;
    }
    const std::string dir = (fs::path(outDir) / f->name).string();
    prepareOutputDirectory(dir);
    const int result = f->study ? executeStudy(plans[nextPlan++], f->name, studyOptions(ranks, dir, jobs))
                                : executeRun(runs[nextRun++], dir, false);
    status = std::max(status, result);
  }
  const ReproductionData data = readReproduction(outDir);
  const std::vector<ClaimCheck> claims = checkClaims(data);
  writeReproductionReport(outDir, data, claims);
  const std::string page = writeReproductionPage(outDir, data, claims);
  for (const ClaimCheck& c : claims) {
    std::printf("%-7s %d. %s (Fig. %s): %s\n", verdictName(c.verdict), c.number,
                c.statement.c_str(), c.figures.c_str(), c.evidence.c_str());
  }
  std::printf("report: %s\n", page.c_str());
  return status;
}

int benchCommand(const Ranks& ranks, BenchOptions options, int jobs) {
  if (options.sceneCase.empty()) options.sceneCase = (fs::path(casesDirectory()) / "bench_scene.json").string();
  if (options.responseStudy.empty()) {
    options.responseStudy = (fs::path(casesDirectory()) / "bench_response.json").string();
  }
  options.jobs = defaultJobs(ranks, jobs);
  const BenchPlan plan = planBench(options);  // every rung checked before anything is written
  prepareOutputDirectory(options.outDir);
  return runBench(plan);
}

}  // namespace granudamp

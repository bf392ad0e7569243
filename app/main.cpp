// granudamp: the command-line front end. Verbs and exit codes follow shared/interface.md:
// 0 success, 2 bad input (nothing written under --out), 1 anything else.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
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
#include "offscreen_context.hpp"
#include "file_io.hpp"
#include "result_json.hpp"
#include "simulation.hpp"
#include "claims.hpp"
#include "reproduction_page.hpp"
#include "simulation_error.hpp"
#include "study_plan.hpp"
#include "study_ranks.hpp"
#include "study_report.hpp"
#include "study_runner.hpp"
#include "trajectory_file.hpp"
#include "trajectory_renderer.hpp"

namespace {

using namespace granudamp;
namespace fs = std::filesystem;

constexpr int kBadInput = 2;
constexpr int kFailure = 1;

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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

void printRenderSummary(const RenderSummary& s, const std::string& dir) {
  std::printf("rendered %d frames into %s: %.1f frames/s end to end (%.1f ms draw, %.1f ms "
              "encode per frame, overlapped)%s%s\n",
              s.frames, dir.c_str(), s.frames / s.wallSeconds, 1e3 * s.renderSeconds / s.frames,
              1e3 * s.encodeSeconds / s.frames, s.contactSheet.empty() ? "" : "; ",
              s.contactSheet.c_str());
}

// A loaded case into outDir (already prepared): result.json, and the trajectory and frames
// when the case asks for them.
int executeRun(const LoadedCase& loaded, const std::string& outDir) {
  const Scene& scene = loaded.scene;
  std::cerr << "granudamp run: " << loaded.derived.particleCount << " particles, step "
            << scene.time.step << " s, settle " << scene.time.settle << " s + excite "
            << scene.time.duration << " s\n";
  RunResult result;
  if (loaded.output.trajectory) {
    TrajectoryWriter writer(outDir, scene);
    const FrameRecorder recorder{
        frameSteps(scene, loaded.output.frameInterval, loaded.output.span),
        [&writer](const World& world) { writer.append(world); }};
    result = runSimulation(scene, &recorder);
    writer.finish();
  } else {
    result = runSimulation(scene);
  }
  const std::string path = (fs::path(outDir) / "result.json").string();
  writeFileAtomically(path, runResultToJson(result, loaded).dump(2) + "\n");
  std::printf("rms_displacement %.6g m, max %.6g m, power_input %.4g W\n",
              result.rmsDisplacement, result.maxDisplacement, result.powerInput);
  std::printf("energy_balance_error %.2e, max_overlap_ratio %.4f, particles_outside %d\n",
              result.balance.relativeError, result.maxOverlapRatio, result.particlesOutside);
  std::printf("%ld steps in %.2f s, %.3g particle-steps/s; wrote %s\n",
              result.settleSteps + result.excitedSteps, result.wallSeconds,
              result.particleStepsPerSecond, path.c_str());
  if (loaded.output.render) {
    const std::string frames = (fs::path(outDir) / "frames").string();
    const RenderSummary summary = renderTrajectory(outDir, frames, loaded.output.rendering);
    printRenderSummary(summary, frames);
  }
  return 0;
}

int runCommand(const std::string& casePath, const std::string& outDir,
               const std::vector<std::string>& overrides) {
  const LoadedCase loaded = loadCase(casePath, overrides);
  prepareOutputDirectory(outDir);
  return executeRun(loaded, outDir);
}

int renderCommand(const std::string& runDir, const std::string& outDir,
                  const RenderSettings& settings) {
  readTrajectory(runDir, false);  // the index is sound before anything is written
  prepareOutputDirectory(outDir);
  printRenderSummary(renderTrajectory(runDir, outDir, settings), outDir);
  return 0;
}

const Ranks* processRanks = nullptr;  // set once in main

int defaultJobs(int jobs) { return jobs > 0 ? jobs : processRanks->defaultThreads(); }

StudyOptions studyOptions(const std::string& outDir, int jobs) {
  StudyOptions options;
  options.outDir = outDir;
  options.jobs = defaultJobs(jobs);
  options.progressBar = isatty(STDERR_FILENO) != 0;
  if (const char* stop = std::getenv("GRANUDAMP_TEST_STOP_AFTER_RUNS")) {
    options.stopAfterRuns = std::atol(stop);
  }
  return options;
}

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
  const fs::path dir(outDir);
  // The report is written even when plotting fails: the points are what took the time.
  StudyPlots plots;
  std::string plotProblem;
  try {
    plots = renderStudyPlots(plan, outcome, outDir, stem);
  } catch (const PlotError& e) {
    plotProblem = e.what();
  }
  writeFileAtomically((dir / "report.json").string(),
                      studyReportJson(plan, outcome, plots).dump(1) + "\n");
  writeFileAtomically((dir / "points.csv").string(), studyPointsCsv(plan, outcome));
  int converged = 0;
  for (const StudyPointRecord& r : outcome.points) converged += r.outcome.converged;
  std::printf("%zu points (%d run, %d cached), %d steady, %zu failed, in %.1f s; wrote %s\n",
              outcome.points.size(), outcome.ran, outcome.reused, converged,
              outcome.failures.size(), outcome.wallSeconds, (dir / "report.json").c_str());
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
  return outcome.failures.empty() && plotProblem.empty() ? 0 : kFailure;
}

// A study over the ranks of an MPI job. Every rank reads the study, only rank 0 writes, and
// all agree that every rank is ready before any of them waits on another.
int studyOverRanks(const Ranks& ranks, const std::string& studyPath,
                   const std::vector<std::string>& overrides, const StudyOptions& options) {
  std::optional<StudyPlan> plan;
  std::exception_ptr problem;
  int code = 0;
  try {
    plan.emplace(loadStudy(studyPath, overrides));
  } catch (const CaseError&) {
    problem = std::current_exception();
    code = kBadInput;
  } catch (const std::exception&) {
    problem = std::current_exception();
    code = kFailure;
  }
  const StartAgreement start = ranks.agreeToStart(code, plan ? studyFingerprint(*plan) : "");
  if (start.code != 0) {
    // Rank 0 says what is wrong; another rank only when the problem is its own.
    if (problem && (ranks.primary() || !start.primaryFailed)) {
      if (!ranks.primary()) std::cerr << "granudamp rank " << ranks.rank() << ":\n";
      std::rethrow_exception(problem);
    }
    return start.code;
  }
  // Only now is --out created: nothing is written when any rank refuses the study.
  std::exception_ptr unusableOut;
  if (ranks.primary()) {
    try {
      prepareOutputDirectory(options.outDir);
    } catch (const BadInput&) {
      unusableOut = std::current_exception();
    }
  }
  if (const int outCode = ranks.fromPrimary(unusableOut ? kBadInput : 0); outCode != 0) {
    if (unusableOut) std::rethrow_exception(unusableOut);
    return outCode;
  }
  if (!ranks.primary()) {
    try {
      runStudyWorker(*plan, options);
    } catch (const std::exception& e) {
      std::cerr << "granudamp rank " << ranks.rank() << ": " << e.what() << "\n";
      ranks.abortAll(kFailure);
    }
    return ranks.fromPrimary(0);
  }
  StudyOptions primary = options;
  primary.ranks = &ranks;
  int result = kFailure;
  try {
    result = executeStudy(*plan, fs::path(studyPath).stem().string(), primary);
  } catch (...) {  // what runStudy throws once every rank is done is an error (exit 1)
    ranks.fromPrimary(kFailure);
    throw;
  }
  return ranks.fromPrimary(result);
}

int studyCommand(const std::string& studyPath, const std::string& outDir,
                 const std::vector<std::string>& overrides, int jobs) {
  const StudyOptions options = studyOptions(outDir, jobs);
  if (processRanks->size() > 1) return studyOverRanks(*processRanks, studyPath, overrides, options);
  const StudyPlan plan = loadStudy(studyPath, overrides);
  prepareOutputDirectory(outDir);
  return executeStudy(plan, fs::path(studyPath).stem().string(), options);
}

std::string casesDirectory() {
  const char* custom = std::getenv("GRANUDAMP_CASES");
  return custom ? custom : GRANUDAMP_CASES_DIR;
}

int reproduceCommand(const std::string& figure, const std::string& outDir,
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
  for (const PaperFigure* f : figures) {
    const std::string dir = (fs::path(outDir) / f->name).string();
    prepareOutputDirectory(dir);
    const int result = f->study ? executeStudy(plans[nextPlan++], f->name, studyOptions(dir, jobs))
                                : executeRun(runs[nextRun++], dir);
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

int benchCommand(BenchOptions options, int jobs) {
  if (options.sceneCase.empty()) options.sceneCase = (fs::path(casesDirectory()) / "bench_scene.json").string();
  if (options.responseStudy.empty()) {
    options.responseStudy = (fs::path(casesDirectory()) / "bench_response.json").string();
  }
  options.jobs = defaultJobs(jobs);
  const BenchPlan plan = planBench(options);  // every rung checked before anything is written
  prepareOutputDirectory(options.outDir);
  return runBench(plan);
}

int validateCommand(const std::string& casePath, const std::vector<std::string>& overrides) {
  if (const nlohmann::json document = readJsonFile(casePath); isStudyDocument(document)) {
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

}  // namespace

int main(int argc, char** argv) {
  std::optional<Ranks> ranks;
  try {
    ranks.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "granudamp: " << e.what() << "\n";
    return kFailure;
  }
  processRanks = &*ranks;
  CLI::App app{"granudamp: DEM simulator of granular impact dampers (Saeki 2002)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", GRANUDAMP_VERSION);

  std::string casePath, outDir;
  std::vector<std::string> overrides;
  const auto addOverrides = [&](CLI::App* verb) {
    verb->add_option("--set", overrides, "override one key: PATH=VALUE (VALUE is JSON)")
        ->type_name("PATH=VALUE")
        ->take_all()
        ->allow_extra_args(false);
  };
  const auto addCaseOptions = [&](CLI::App* verb) {
    verb->add_option("CASE", casePath, "case or study file (JSON)")->required();
    addOverrides(verb);
  };
  CLI::App* run = app.add_subcommand("run", "one simulation; writes DIR/result.json");
  addCaseOptions(run);
  run->add_option("--out", outDir, "output directory")->required();
  CLI::App* validate =
      app.add_subcommand("validate", "check a case or study and print it with defaults filled in");
  addCaseOptions(validate);
  int jobs = 0;
  CLI::App* study = app.add_subcommand("study", "a parameter study; writes DIR/report.json");
  addCaseOptions(study);
  study->add_option("--out", outDir, "output directory (finished points there are reused)")
      ->required();
  study->add_option("--jobs", jobs, "points run at once (default: all cores)")
      ->check(CLI::Range(1, 1024));
  std::string figure;
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "run a figure of the paper (or all) and write index.html");
  reproduce->add_option("FIGURE", figure, "fig3a ... fig9b, or all")->required();
  reproduce->add_option("--out", outDir, "output directory (finished points there are reused)")
      ->required();
  reproduce->add_option("--jobs", jobs, "points run at once (default: all cores)")
      ->check(CLI::Range(1, 1024));
  addOverrides(reproduce);

  BenchOptions benchOptions;
  CLI::App* bench = app.add_subcommand("bench", "the speed-against-error report; writes DIR/bench.json");
  bench->add_option("--out", outDir, "output directory (finished runs there are reused)")->required();
  bench->add_option("--scene", benchOptions.sceneCase, "case of the scene ladder (default: cases/bench_scene.json)");
  bench->add_option("--response", benchOptions.responseStudy,
                    "study of the response ladder (default: cases/bench_response.json)");
  bench->add_flag("--quick", benchOptions.quick, "short runs on two seeds (a check, not a measurement)");
  bench->add_option("--jobs", jobs, "runs at once (default: all cores)")->check(CLI::Range(1, 1024));
  addOverrides(bench);

  std::string runDir, view = "perspective", colour = "speed";
  RenderSettings rendering;
  bool noContactSheet = false, noMarks = false;
  CLI::App* render = app.add_subcommand("render", "turn a run's trajectory into PNG frames");
  render->add_option("DIR", runDir, "a run's output directory (holding trajectory.json)")->required();
  render->add_option("--out", outDir, "directory for the frames")->required();
  render->add_option("--view", view, "perspective, side (x-y) or top (x-z)")
      ->check(CLI::IsMember({"perspective", "side", "top"}));
  render->add_option("--colour", colour, "speed, contact or single")
      ->check(CLI::IsMember({"speed", "contact", "single"}));
  render->add_option("--width", rendering.width, "pixels")->check(CLI::Range(16, 8192));
  render->add_option("--height", rendering.height, "pixels")->check(CLI::Range(16, 8192));
  render->add_option("--speed-max", rendering.speedMax, "m/s, top of the colour bar (0: auto)")
      ->check(CLI::NonNegativeNumber);
  render->add_flag("--vtk", rendering.vtk, "also write VTK PolyData and a .pvd for ParaView");
  render->add_flag("--no-contact-sheet", noContactSheet, "skip contact_sheet.png");
  render->add_flag("--no-marks", noMarks, "plain spheres, without the rotation band");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "granudamp: " << e.what() << "\n" << "run 'granudamp --help' for usage\n";
    return kBadInput;
  }

  if (ranks->size() > 1 && !study->parsed()) {
    if (ranks->primary()) {
      std::cerr << "granudamp: only 'study' runs over MPI ranks; start '"
                << app.get_subcommands().front()->get_name() << "' without mpirun or srun\n";
    }
    return kBadInput;
  }
  try {
    if (run->parsed()) return runCommand(casePath, outDir, overrides);
    if (validate->parsed()) return validateCommand(casePath, overrides);
    if (study->parsed()) return studyCommand(casePath, outDir, overrides, jobs);
    if (reproduce->parsed()) return reproduceCommand(figure, outDir, overrides, jobs);
    if (bench->parsed()) {
      benchOptions.outDir = outDir;
      benchOptions.overrides = overrides;
      return benchCommand(benchOptions, jobs);
    }
    if (render->parsed()) {
      rendering.view = view == "side" ? ViewChoice::Side
                       : view == "top" ? ViewChoice::Top : ViewChoice::Perspective;
      rendering.colour = colour == "contact" ? ColourChoice::Contact
                         : colour == "single" ? ColourChoice::Single : ColourChoice::Speed;
      rendering.contactSheet = !noContactSheet;
      rendering.marks = !noMarks;
      return renderCommand(runDir, outDir, rendering);
    }
  } catch (const CaseError& e) {
    for (const std::string& line : e.problems()) std::cerr << line << "\n";
    return kBadInput;
  } catch (const TrajectoryError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const RenderError& e) {
    std::cerr << "granudamp: rendering failed: " << e.what() << "\n";
    return kFailure;
  } catch (const BadInput& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const SimulationError& e) {
    std::cerr << "granudamp: " << e.what() << "\n";
    return kFailure;
  } catch (const std::exception& e) {
    std::cerr << "granudamp: " << e.what() << "\n";
    return kFailure;
  }
  return kFailure;
}

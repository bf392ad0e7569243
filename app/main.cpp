// granudamp: the command-line front end. Verbs and exit codes follow shared/interface.md:
// 0 success, 2 bad input (nothing written under --out), 1 anything else. This file holds the
// command line (CLI11) and the error reporting; verbs.cpp does what each verb says.
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "case_schema.hpp"
#include "checkpoint_file.hpp"
#include "offscreen_context.hpp"
#include "study_start.hpp"
#include "trajectory_file.hpp"
#include "verbs.hpp"

namespace {

using namespace granudamp;

// What the command line says, filled in by CLI11; verbs share the fields of options they share.
struct Arguments {
  std::string casePath, outDir, figure, runDir;
  std::vector<std::string> overrides;
  int jobs = 0;
  int threads = 0;
  BenchOptions bench;
  std::string view = kViews[0].name, colour = kColours[0].name;
  RenderSettings rendering;
  bool noContactSheet = false, noMarks = false;
  bool strict = false;  // run: warnings exit 1
  bool resume = false;  // run: from DIR's checkpoint
};

struct Verbs {
  CLI::App *run, *validate, *study, *design, *reproduce, *bench, *render;
};

void addOverrides(CLI::App* verb, Arguments& a) {
  verb->add_option("--set", a.overrides, "override one key: PATH=VALUE (VALUE is JSON)")
      ->type_name("PATH=VALUE")
      ->take_all()
      ->allow_extra_args(false);
}

void addCaseOptions(CLI::App* verb, Arguments& a) {
  verb->add_option("CASE", a.casePath, "case or study file (JSON)")->required();
  addOverrides(verb, a);
}

void addJobs(CLI::App* verb, Arguments& a, const char* description) {
  verb->add_option("--jobs", a.jobs, description)->check(CLI::Range(1, 1024));
}

CLI::App* addRun(CLI::App& app, Arguments& a) {
  CLI::App* run = app.add_subcommand("run", "one simulation; writes DIR/result.json");
  addCaseOptions(run, a);
  run->add_option("--out", a.outDir, "output directory")->required();
  run->add_option("--threads", a.threads,
                  "threads of the one simulation (default: all cores from 4,000 particles, "
                  "else 1; any count gives the same results)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--strict", a.strict,
                "exit 1 when the run ends with warnings (the model out of its depth)");
  run->add_flag("--resume", a.resume,
                "continue from DIR/checkpoint.bin (output.checkpoint.interval) where a killed "
                "run of the same case left it; ends with the bits of an uninterrupted run");
  return run;
}

CLI::App* addValidate(CLI::App& app, Arguments& a) {
  CLI::App* validate =
      app.add_subcommand("validate", "check a case or study and print it with defaults filled in");
  addCaseOptions(validate, a);
  return validate;
}

CLI::App* addStudy(CLI::App& app, Arguments& a) {
  CLI::App* study = app.add_subcommand("study", "a parameter study; writes DIR/report.json");
  addCaseOptions(study, a);
  study->add_option("--out", a.outDir, "output directory (finished points there are reused)")
      ->required();
  addJobs(study, a, "points run at once (default: all cores)");
  return study;
}

CLI::App* addDesign(CLI::App& app, Arguments& a) {
  CLI::App* design = app.add_subcommand(
      "design", "the best damper for a structure, by Bayesian optimization; writes DIR/design.json");
  design->add_option("DESIGN", a.casePath, "design file (JSON, kind \"design\")")->required();
  addOverrides(design, a);
  design->add_option("--out", a.outDir, "output directory (finished points there are reused)")
      ->required();
  addJobs(design, a, "points of a design's peak search run at once (default: all cores)");
  return design;
}

CLI::App* addReproduce(CLI::App& app, Arguments& a) {
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "run a figure of the paper (or all) and write index.html");
  reproduce->add_option("FIGURE", a.figure, "fig3a ... fig9b, or all")->required();
  reproduce->add_option("--out", a.outDir, "output directory (finished points there are reused)")
      ->required();
  addJobs(reproduce, a, "points run at once (default: all cores)");
  addOverrides(reproduce, a);
  return reproduce;
}

CLI::App* addBench(CLI::App& app, Arguments& a) {
  CLI::App* bench = app.add_subcommand("bench", "the speed-against-error report; writes DIR/bench.json");
  bench->add_option("--out", a.outDir, "output directory (finished runs there are reused)")->required();
  bench->add_option("--scene", a.bench.sceneCase, "case of the scene ladder (default: cases/bench_scene.json)");
  bench->add_option("--response", a.bench.responseStudy,
                    "study of the response ladder (default: cases/bench_response.json)");
  bench->add_flag("--quick", a.bench.quick, "short runs on two seeds (a check, not a measurement)");
  addJobs(bench, a, "runs at once (default: all cores)");
  addOverrides(bench, a);
  return bench;
}

CLI::App* addRender(CLI::App& app, Arguments& a) {
  RenderSettings& rendering = a.rendering;
  CLI::App* render = app.add_subcommand("render", "turn a run's trajectory into PNG frames");
  render->add_option("DIR", a.runDir, "a run's output directory (holding trajectory.json)")->required();
  render->add_option("--out", a.outDir, "directory for the frames")->required();
  render->add_option("--view", a.view, "perspective, side (x-y) or top (x-z)")
      ->check(CLI::IsMember(choiceNames(kViews)));
  render->add_option("--colour", a.colour, "speed, contact or single")
      ->check(CLI::IsMember(choiceNames(kColours)));
  render->add_option("--width", rendering.width, "pixels")->check(CLI::Range(16, 8192));
  render->add_option("--height", rendering.height, "pixels")->check(CLI::Range(16, 8192));
  render->add_option("--speed-max", rendering.speedMax, "m/s, top of the colour bar (0: auto)")
      ->check(CLI::NonNegativeNumber);
  render->add_flag("--vtk", rendering.vtk, "also write VTK PolyData and a .pvd for ParaView");
  render->add_flag("--video", rendering.video,
                   "also flow.mp4 (H.264) and flow.webp (a looping animation), through ffmpeg");
  render->add_flag("--no-contact-sheet", a.noContactSheet, "skip contact_sheet.png");
  render->add_flag("--no-marks", a.noMarks, "plain spheres, without the rotation band");
  return render;
}

int dispatch(const Verbs& verbs, Arguments& a, const Ranks& ranks) {
  if (verbs.run->parsed()) return runCommand(a.casePath, a.outDir, a.overrides, a.threads, a.strict, a.resume);
  if (verbs.validate->parsed()) return validateCommand(a.casePath, a.overrides);
  if (verbs.study->parsed()) return studyCommand(ranks, a.casePath, a.outDir, a.overrides, a.jobs);
  if (verbs.design->parsed()) return designCommand(ranks, a.casePath, a.outDir, a.overrides, a.jobs);
  if (verbs.reproduce->parsed()) {
    return reproduceCommand(ranks, a.figure, a.outDir, a.overrides, a.jobs);
  }
  if (verbs.bench->parsed()) {
    a.bench.outDir = a.outDir;
    a.bench.overrides = a.overrides;
    return benchCommand(ranks, a.bench, a.jobs);
  }
  if (verbs.render->parsed()) {
    a.rendering.view = valueNamed(kViews, a.view);
    a.rendering.colour = valueNamed(kColours, a.colour);
    a.rendering.contactSheet = !a.noContactSheet;
    a.rendering.marks = !a.noMarks;
    return renderCommand(a.runDir, a.outDir, a.rendering);
  }
  return kExitFailure;
}

// The verb's exit code; what it throws said on stderr, as bad input or as a failure.
int dispatchReportingErrors(const Verbs& verbs, Arguments& a, const Ranks& ranks) {
  try {
    return dispatch(verbs, a, ranks);
  } catch (const CaseError& e) {
    for (const std::string& line : e.problems()) std::cerr << line << "\n";
    return kExitBadInput;
  } catch (const TrajectoryError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const RenderError& e) {
    std::cerr << "granudamp: rendering failed: " << e.what() << "\n";
    return kExitFailure;
  } catch (const BadInput& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const CheckpointError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // an unstable simulation among them
    std::cerr << "granudamp: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which is reported with
  // the file's name, instead of killing the process with nothing said.
  std::signal(SIGXFSZ, SIG_IGN);
  std::optional<Ranks> ranks;
  try {
    ranks.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "granudamp: " << e.what() << "\n";
    return kExitFailure;
  }
  CLI::App app{"granudamp: DEM simulator of granular impact dampers (Saeki 2002)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", GRANUDAMP_VERSION);
  Arguments arguments;
  // In the order --help lists them.
  const Verbs verbs{addRun(app, arguments),   addValidate(app, arguments),
                    addStudy(app, arguments), addDesign(app, arguments),
                    addReproduce(app, arguments),
                    addBench(app, arguments), addRender(app, arguments)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "granudamp: " << e.what() << "\n" << "run 'granudamp --help' for usage\n";
    return kExitBadInput;
  }
  if (ranks->size() > 1 && !verbs.study->parsed()) {
    if (ranks->primary()) {
      std::cerr << "granudamp: only 'study' runs over MPI ranks; start '"
                << app.get_subcommands().front()->get_name() << "' without mpirun or srun\n";
    }
    return kExitBadInput;
  }
  return dispatchReportingErrors(verbs, arguments, *ranks);
}

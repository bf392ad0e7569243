// `granudamp run CASE --out DIR`: one simulation.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "exit_codes.hpp"
#include "number_format.hpp"
#include "output_directory.hpp"
#include "run_driver.hpp"
#include "run_service.hpp"
#include "stop_signals.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace fs = std::filesystem;

namespace {

struct RunArguments {
  std::string casePath, outDir;
  std::vector<std::string> overrides;
  int threads = 0;
  bool strict = false;  // warnings exit 1
  bool resume = false;  // from DIR's checkpoint
};

void printRun(const RunRecord& run, const std::string& outDir) {
  const RunResult& result = run.result;
  std::printf("rms_displacement %.6g m, max %.6g m, power_input %.4g W\n",
              result.rmsDisplacement, result.maxDisplacement, result.powerInput);
  std::printf("energy_balance_error %.2e, max_overlap_ratio %.4f, particles_outside %d\n",
              result.balance.relativeError, result.maxOverlapRatio, result.particlesOutside);
  if (const nlohmann::json* decay = run.json.contains("decay") ? &run.json["decay"] : nullptr) {
    const auto& zeta = (*decay)["equivalent_damping_ratio"];
    std::printf("decay: %zu peaks, equivalent damping %s, the bed took %.3g J (%.0f%% of the "
                "released energy); decay.csv, decay.png\n",
                (*decay)["t"].size(),
                zeta.empty() ? "unknown (fewer than two peaks)"
                             : ("from " + formatValue(zeta.front().get<double>(), 3) + " to " +
                                formatValue(zeta.back().get<double>(), 3))
                                   .c_str(),
                (*decay)["bed_dissipated"].get<double>(),
                100.0 * (*decay)["bed_dissipated_fraction"].get<double>());
  }
  if (run.json.contains("random") && result.spectra) {
    const nlohmann::json& random = run.json["random"];
    std::printf("random: input r.m.s. %.4g %s (the band's nominal %.4g), spectra over %d "
                "segments; spectra.csv, spectra.png, transfer.png\n",
                random["input_rms"].get<double>(), random["input_unit"].get<std::string>().c_str(),
                random["nominal_input_rms"].get<double>(), result.spectra->segments);
  }
  std::printf("%ld steps in %.2f s, %.3g particle-steps/s; wrote %s\n",
              result.settleSteps + result.excitedSteps, result.wallSeconds,
              result.particleStepsPerSecond, run.resultPath.c_str());
  if (run.render) printRenderSummary(*run.render, (fs::path(outDir) / "frames").string());
  for (const nlohmann::json& w : run.json["warnings"]) {
    std::cerr << "warning: " << w["code"].get<std::string>() << ": "
              << w["message"].get<std::string>() << "\n";
  }
}

}  // namespace

int runAndPrint(const LoadedCase& loaded, const std::string& outDir, bool strict, bool resume) {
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
    return exitCodeForSignal(StopSignals::signal());
  }
  printRun(run, outDir);
  return strict && !run.json["warnings"].empty() ? kExitFailure : kExitSuccess;
}

Verb addRunVerb(CLI::App& app) {
  const auto a = std::make_shared<RunArguments>();
  CLI::App* run = app.add_subcommand("run", "one simulation; writes DIR/result.json");
  run->add_option("CASE", a->casePath, "case or study file (JSON)")->required();
  addOverrides(run, a->overrides);
  run->add_option("--out", a->outDir, "output directory")->required();
  run->add_option("--threads", a->threads,
                  "threads of the one simulation (default: all cores from 4,000 particles, "
                  "else 1; any count gives the same results)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--strict", a->strict,
                "exit 1 when the run ends with warnings (the model out of its depth)");
  run->add_flag("--resume", a->resume,
                "continue from DIR/checkpoint.bin (output.checkpoint.interval) where a killed "
                "run of the same case left it; ends with the bits of an uninterrupted run");
  return {run, [a] {
            const LoadedCase loaded = loadRunCase(a->casePath, a->overrides, a->threads);
            prepareOutputDirectory(a->outDir);
            const StopSignals stop;
            return runAndPrint(loaded, a->outDir, a->strict, a->resume);
          }};
}

}  // namespace granudamp

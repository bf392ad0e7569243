#include "run_service.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "checkpoint_file.hpp"
#include "drive_report.hpp"
#include "file_io.hpp"
#include "point_keys.hpp"
#include "result_json.hpp"
#include "run_driver.hpp"
#include "stop_signals.hpp"
#include "timeseries_file.hpp"
#include "trajectory_file.hpp"

namespace granudamp {

namespace fs = std::filesystem;

namespace {

// From this many particles a run uses every core by default: below it, a step is too short
// (under ~0.2 ms) for a team's two barriers a stage to pay.
constexpr int kThreadedRunMinimum = 4000;

// What a run's checkpoint belongs to: its resolved case (the code is checked beside it).
std::string runCaseKey(const LoadedCase& loaded) {
  return contentKey({{"run", loaded.resolved}});
}

// The files a run writes as it goes (the time series, the trajectory) and the recorders that
// feed them; they continue where a checkpoint left them. Not movable: the recorders hold it.
struct RunOutputs {
  std::optional<TimeSeriesWriter> series;
  SeriesRecorder sampler;
  std::optional<TrajectoryWriter> trajectory;
  FrameRecorder recorder;

  RunOutputs() = default;
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;
};

void openOutputs(RunOutputs& outputs, const LoadedCase& loaded, const std::string& outDir,
                 const std::optional<CheckpointFile>& from) {
  const Scene& scene = loaded.scene;
  const auto position = [&from](const char* file) { return from->outputs.at(file); };
  if (loaded.output.seriesInterval > 0.0) {
    if (from) {
      outputs.series.emplace(outDir, position("timeseries"));
    } else {
      outputs.series.emplace(outDir);
    }
    outputs.sampler.interval =
        std::max(1L, std::lround(loaded.output.seriesInterval / scene.time.step));
    outputs.sampler.sample = [&outputs](const World& world) { outputs.series->append(world); };
  }
  if (loaded.output.trajectory) {
    if (from) {
      outputs.trajectory.emplace(outDir, scene, position("trajectory"));
    } else {
      outputs.trajectory.emplace(outDir, scene);
    }
    outputs.recorder = FrameRecorder{
        frameSteps(scene, loaded.output.frameInterval, loaded.output.span),
        [&outputs](const World& world) { outputs.trajectory->append(world); }};
  }
}

// Checkpoints into checkpointPath at the case's interval and on a stop signal, each with
// where the output files stood.
RunCheckpoints runCheckpoints(const LoadedCase& loaded, const std::string& checkpointPath,
                              const std::optional<CheckpointFile>& from,
                              RunOutputs& outputs) {
  RunCheckpoints checkpoints;
  if (!from) fs::remove(checkpointPath);  // an earlier run's is not this one's
  checkpoints.intervalSteps = checkpointIntervalSteps(loaded);
  checkpoints.stop = &StopSignals::requested();
  checkpoints.write = [&loaded, &checkpointPath, &outputs](const std::vector<unsigned char>& state) {
    CheckpointFile file{checkpointCode(), runCaseKey(loaded), nlohmann::json::object(), state};
    if (outputs.series) file.outputs["timeseries"] = outputs.series->position();
    if (outputs.trajectory) file.outputs["trajectory"] = outputs.trajectory->position();
    writeCheckpoint(checkpointPath, file);
  };
  if (from) checkpoints.resume = from->runState;
  return checkpoints;
}

}  // namespace

LoadedCase loadRunCase(const std::string& casePath, const std::vector<std::string>& overrides,
                       int threads) {
  LoadedCase loaded = loadCase(casePath, overrides);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  loaded.scene.threads =
      threads > 0 ? threads : (loaded.derived.particleCount >= kThreadedRunMinimum ? cores : 1);
  return loaded;
}

RunRecord runCaseInto(const LoadedCase& loaded, const std::string& outDir, bool resume) {
  RunRecord run;
  const bool writing = !outDir.empty();
  const std::string checkpointPath = (fs::path(outDir) / "checkpoint.bin").string();
  std::optional<CheckpointFile> from;
  if (resume) from = readCheckpointFor(checkpointPath, runCaseKey(loaded));
  RunOutputs outputs;
  if (writing) openOutputs(outputs, loaded, outDir, from);
  std::optional<RunCheckpoints> checkpoints;
  if (writing) checkpoints = runCheckpoints(loaded, checkpointPath, from, outputs);
  try {
    run.result = runSimulation(loaded.scene, outputs.trajectory ? &outputs.recorder : nullptr,
                               outputs.series ? &outputs.sampler : nullptr,
                               checkpoints ? &*checkpoints : nullptr);
  } catch (const std::invalid_argument& e) {  // the checkpoint's state is not this scene's
    if (!from) throw;
    throw CheckpointError(checkpointPath + ": " + e.what() + "; run again without --resume");
  }
  if (outputs.trajectory) outputs.trajectory->finish();
  run.json = runResultToJson(run.result, loaded);
  if (!writing) return run;
  run.resultPath = (fs::path(outDir) / "result.json").string();
  writeFileAtomically(run.resultPath, run.json.dump(2) + "\n");
  writeDriveFiles(run.result, loaded, outDir);
  fs::remove(checkpointPath);  // the run is whole: result.json is what it was for
  if (loaded.output.render) {
    run.render = renderTrajectory(outDir, (fs::path(outDir) / "frames").string(),
                                  loaded.output.rendering);
  }
  return run;
}

}  // namespace granudamp

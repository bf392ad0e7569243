#include "bench_samples.hpp"

#include <filesystem>
#include <optional>

#include "point_keys.hpp"
#include "record_cache.hpp"
#include "simulation.hpp"
#include "simulation_error.hpp"
#include "study_runner.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// One scene run as the cache keeps it (DIR/scene/KEY.json).
struct SceneRecord {
  double rmsDisplacement = 0.0, wallSeconds = 0.0, particleSteps = 0.0;
  double rmsCiLow = 0.0, rmsCiHigh = 0.0;  // the window's interval (at kConfidence)
  int batches = 0;
  double timeStep = 0.0, energyBalanceError = 0.0, maxOverlapRatio = 0.0;  // for a reader
};

json sceneRecordJson(const SceneRecord& r) {
  return {{"rms_displacement", r.rmsDisplacement},
          {"rms_ci_low", r.rmsCiLow},
          {"rms_ci_high", r.rmsCiHigh},
          {"interval_batches", r.batches},
          {"wall_seconds", r.wallSeconds},
          {"particle_steps", r.particleSteps},
          {"time_step", r.timeStep},
          {"energy_balance_error", r.energyBalanceError},
          {"max_overlap_ratio", r.maxOverlapRatio}};
}

// A cached record with what the ladder reads; nullopt: missing or damaged, run it again.
std::optional<SceneRecord> cachedSceneRecord(const RecordCache& cache, const std::string& key) {
  const std::optional<json> j = cache.record(key);
  if (!j) return std::nullopt;
  for (const char* field : {"rms_displacement", "wall_seconds", "particle_steps", "rms_ci_low",
                            "rms_ci_high", "interval_batches"}) {
    if (!j->contains(field) || !(*j)[field].is_number()) return std::nullopt;
  }
  SceneRecord r;
  r.rmsDisplacement = (*j)["rms_displacement"].get<double>();
  r.rmsCiLow = (*j)["rms_ci_low"].get<double>();
  r.rmsCiHigh = (*j)["rms_ci_high"].get<double>();
  r.batches = (*j)["interval_batches"].get<int>();
  r.wallSeconds = (*j)["wall_seconds"].get<double>();
  r.particleSteps = (*j)["particle_steps"].get<double>();
  return r;
}

}  // namespace

BenchSample runSceneSample(const BenchOptions& options, const LoadedCase& loaded, int seed) {
  BenchSample s;
  s.seed = seed;
  const RecordCache cache(fs::path(options.outDir) / "scene");
  const std::string key = contentKey({{"bench", "scene"}, {"case", loaded.resolved}});
  std::optional<SceneRecord> record = cachedSceneRecord(cache, key);
  if (!record) {
    try {
      const RunResult r = runSimulation(loaded.scene);
      record = SceneRecord{r.rmsDisplacement,
                           r.wallSeconds,
                           static_cast<double>(r.particleCount) *
                               static_cast<double>(r.settleSteps + r.excitedSteps),
                           r.rmsInterval.rms.low,
                           r.rmsInterval.rms.high,
                           r.rmsInterval.batches,
                           r.timeStep,
                           r.balance.relativeError,
                           r.maxOverlapRatio};
      cache.writeRecord(key, sceneRecordJson(*record));
      s.simulated = 1;
    } catch (const SimulationError& e) {
      s.failure = e.what();
      return s;
    }
  }
  s.values = {Interval{record->rmsDisplacement, record->rmsCiLow, record->rmsCiHigh, kConfidence,
                       record->batches >= 2 ? record->batches - 1.0 : 0.0}};
  s.seconds = record->wallSeconds;
  s.particleSteps = record->particleSteps;
  return s;
}

BenchSample runResponseSample(const BenchOptions& options, const StudyPlan& plan, int seed,
                              std::vector<double>& x) {
  StudyOptions so;
  so.outDir = (fs::path(options.outDir) / "response").string();
  so.jobs = 1;
  const StudyOutcome outcome = runStudy(plan, so);
  BenchSample s;
  s.seed = seed;
  if (!outcome.failures.empty()) {
    s.failure = outcome.failures.front();
    return s;
  }
  s.simulated = outcome.ran;
  x.clear();
  for (const StudyPointRecord* p : sortedPoints(outcome, 0, SweepDirection::Up)) {
    x.push_back(p->x);
    const PointOutcome& r = p->outcome;
    s.values.push_back(r.rms);
    s.seconds += r.wallSeconds;
    s.particleSteps += static_cast<double>(r.particleCount) * static_cast<double>(r.steps);
    s.converged = s.converged && r.converged;
  }
  return s;
}

}  // namespace granudamp

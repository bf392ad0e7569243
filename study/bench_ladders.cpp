#include "bench_ladders.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>

#include "bench_samples.hpp"
#include "case_loader.hpp"
#include "parallel_for.hpp"
#include "output_analysis.hpp"
#include "statistics.hpp"
#include "study_runner.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::vector<int> seeds(bool quick, const std::string& ladder) {
  if (quick || ladder == "response") return {1, 2};
  return {1, 2, 3};
}

std::vector<std::string> assignments(const json& set) {
  std::vector<std::string> out;
  for (const auto& [key, value] : set.items()) out.push_back(key + "=" + value.dump());
  return out;
}

// The overrides of one run: the user's, the quick settings (with --quick), the rung's, the seed.
std::vector<std::string> runOverrides(const BenchOptions& options,
                                      const std::vector<const char*>& quickSettings,
                                      const json& set, int seed) {
  std::vector<std::string> o = options.overrides;
  if (options.quick) o.insert(o.end(), quickSettings.begin(), quickSettings.end());
  for (std::string& a : assignments(set)) o.push_back(std::move(a));
  o.push_back("particles.seed=" + std::to_string(seed));
  return o;
}

const std::vector<const char*> kQuickScene = {"time.settle=0.02", "time.duration=0.1",
                                              "time.window=0.09"};
// (A response point runs at least steady_state.blocks blocks, whatever max_time says.)
const std::vector<const char*> kQuickResponse = {"x.values=[11.25]", "steady_state.max_time=0.3",
                                                 "steady_state.blocks=10", "time.settle=0.02"};

// Per value: the seeds' estimates pooled as a study pools starts (the mean of their means,
// an interval from their combined standard errors that holds every seed's mean).
void summarize(BenchResult& r) {
  std::vector<const BenchSample*> ok;
  for (const BenchSample& s : r.samples) {
    if (s.failure.empty()) ok.push_back(&s);
  }
  const std::size_t values = ok.empty() ? 0 : ok.front()->values.size();
  const bool sameLength = std::all_of(ok.begin(), ok.end(), [&](const BenchSample* sample) {
    return sample->values.size() == values;
  });
  r.failed = ok.empty() || ok.size() < r.samples.size() || !sameLength || values == 0;
  if (r.failed) return;
  r.mean.assign(values, 0.0);
  r.halfWidth.assign(values, 0.0);
  std::vector<double> relative;
  for (std::size_t v = 0; v < values; ++v) {
    std::vector<Interval> column;
    for (const BenchSample* s : ok) column.push_back(s->values[v]);
    const Interval p = poolRmsStarts(column).interval;
    r.mean[v] = p.value;
    r.halfWidth[v] = p.halfWidth();
    relative.push_back(p.relativeHalfWidth());
  }
  r.relativeHalfWidth = mean(relative);
  double seconds = 0.0, steps = 0.0;
  for (const BenchSample* s : ok) {
    seconds += s->seconds;
    steps += s->particleSteps;
  }
  r.seconds = seconds / static_cast<double>(ok.size());
  r.particleStepsPerSecond = seconds > 0.0 ? steps / seconds : 0.0;
}

}  // namespace

void judgeLadder(BenchLadder& ladder) {
  for (BenchResult& r : ladder.results) summarize(r);
  const BenchResult& ref = ladder.results.front();
  for (BenchResult& r : ladder.results) {
    r.judged = !r.failed && !ref.failed && r.mean.size() == ref.mean.size() &&
               (ladder.x.empty() || ladder.x.size() == ref.mean.size());
    if (!r.judged) continue;
    // Each deviation's uncertainty, relative to the reference: the rung's and the reference's
    // combined (differenceHalfWidth; they run the same seeds).
    const auto combined = [&](std::size_t v, std::size_t refV) {
      return (&r == &ref ? r.halfWidth[v] : differenceHalfWidth(r.halfWidth[v], ref.halfWidth[refV])) /
             ref.mean[refV];
    };
    std::vector<double> deviations, uncertainties;
    for (std::size_t v = 0; v < r.mean.size(); ++v) {
      deviations.push_back(std::abs(r.mean[v] - ref.mean[v]) / ref.mean[v]);
      uncertainties.push_back(combined(v, v));
    }
    r.curveError = mean(deviations);
    const double curveUncertainty = mean(uncertainties);
    const std::size_t peak = argMax(r.mean), refPeak = argMax(ref.mean);
    r.peakError = std::abs(r.mean[peak] - ref.mean[refPeak]) / ref.mean[refPeak];
    const double peakUncertainty = combined(peak, refPeak);
    if (!ladder.x.empty()) {
      r.peakFrequency = ladder.x[peak];
      r.peakFrequencyError = std::abs(ladder.x[peak] - ladder.x[refPeak]);
    }
    // The response's figures of merit are its peaks (Figs. 7-9), so the peak counts too:
    // the error is the larger of the two, its bound (error + uncertainty) the larger bound.
    r.error = r.curveError;
    r.uncertainty = curveUncertainty;
    r.resolved = r.curveError > curveUncertainty;
    if (!ladder.x.empty()) {
      const double bound = std::max(r.curveError + curveUncertainty, r.peakError + peakUncertainty);
      r.error = std::max(r.curveError, r.peakError);
      r.uncertainty = bound - r.error;
      r.resolved = r.resolved || r.peakError > peakUncertainty;
    }
  }
  for (BenchResult& r : ladder.results) {
    if (!r.judged) continue;
    r.pareto = std::none_of(ladder.results.begin(), ladder.results.end(), [&](const BenchResult& o) {
      return o.judged && &o != &r && o.seconds <= r.seconds && o.error <= r.error &&
             (o.seconds < r.seconds || o.error < r.error);
    });
  }
}

int cheapestWithin(const BenchLadder& ladder, double tolerance) {
  int best = -1;
  for (std::size_t k = 0; k < ladder.results.size(); ++k) {
    const BenchResult& r = ladder.results[k];
    if (!r.judged || r.error + r.uncertainty > tolerance) continue;
    if (best < 0 || r.seconds < ladder.results[best].seconds) best = static_cast<int>(k);
  }
  return best;
}

BenchPlan planBench(const BenchOptions& options) {
  // Keys every rung sets (a --set of one would never apply) or that would make rungs equal
  // (a fixed time.step voids the steps-per-contact ladder). Keys that some rungs set (friction,
  // alpha, the tangential law, ...) apply to all the others, the reference included.
  const std::vector<std::string> ladderKeys = {"particles.seed", "time.step",
                                               "time.steps_per_contact"};
  for (const std::string& o : options.overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (std::find(ladderKeys.begin(), ladderKeys.end(), key) != ladderKeys.end() ||
        isStudyKey(key)) {
      throw CaseError({"bench: --set " + o + ": the ladders set '" + key + "' themselves"});
    }
  }
  BenchPlan plan{options, loadCase(options.sceneCase, options.overrides), {}, {}};
  for (std::size_t k = 0; k < sceneRungs().size(); ++k) {
    const std::vector<int> s = seeds(options.quick, "scene");
    for (std::size_t slot = 0; slot < s.size(); ++slot) {
      plan.sceneRuns.push_back(
          {static_cast<int>(k), static_cast<int>(slot), s[slot],
           loadCase(options.sceneCase,
                    runOverrides(options, kQuickScene,
                                 sceneRungs()[k].set,
                                 s[slot]))});
    }
  }
  const json study = readJsonFile(options.responseStudy);
  const std::string directory = fs::path(options.responseStudy).parent_path().string();
  for (std::size_t k = 0; k < responseRungs().size(); ++k) {
    const std::vector<int> s = seeds(options.quick, "response");
    for (std::size_t slot = 0; slot < s.size(); ++slot) {
      plan.responseRuns.push_back(
          {static_cast<int>(k), static_cast<int>(slot), s[slot],
           resolveStudy(study, options.responseStudy, directory,
                        runOverrides(options, kQuickResponse, responseRungs()[k].set, s[slot]))});
    }
  }
  return plan;
}

namespace {

// Stores finished samples and logs each (under a lock: several threads finish at once).
class SampleLog {
 public:
  void record(BenchLadder& ladder, int rung, int slot, int seed, std::size_t total,
              BenchSample s) {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(stderr, "bench %s %d/%zu: %s, seed %d: %s\n", ladder.name.c_str(), ++done_,
                 total, ladder.results[rung].rung.label.c_str(), seed,
                 s.failure.empty() ? (std::to_string(s.seconds) + " s").c_str() : s.failure.c_str());
    ladder.results[rung].samples[slot] = std::move(s);
  }
  void restart() { done_ = 0; }

 private:
  std::mutex mutex_;
  int done_ = 0;
};

void runSceneLadder(const BenchPlan& plan, BenchLadder& scene, SampleLog& log) {
  // Costliest first, so that the pool does not end on one long run.
  std::vector<const BenchPlan::SceneRun*> order;
  for (const auto& run : plan.sceneRuns) order.push_back(&run);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    return a->loaded.scene.time.step < b->loaded.scene.time.step;
  });
  parallelFor(static_cast<int>(order.size()), plan.options.jobs, [&](int k) {
    const BenchPlan::SceneRun& run = *order[k];
    log.record(scene, run.rung, run.slot, run.seed, order.size(),
               runSceneSample(plan.options, run.loaded, run.seed));
  });
}

void runResponseLadder(const BenchPlan& plan, BenchLadder& response, SampleLog& log) {
  std::vector<std::vector<double>> xs(plan.responseRuns.size());
  parallelFor(static_cast<int>(plan.responseRuns.size()), plan.options.jobs, [&](int k) {
    const BenchPlan::ResponseRun& run = plan.responseRuns[k];
    log.record(response, run.rung, run.slot, run.seed, plan.responseRuns.size(),
               runResponseSample(plan.options, run.plan, run.seed, xs[k]));
  });
  // Every rung sweeps the same x values (the study's); the first that ran gives them.
  for (const std::vector<double>& x : xs) {
    if (!x.empty()) {
      response.x = x;
      break;
    }
  }
}

BenchLadder emptyLadder(const char* name, const std::vector<BenchRung>& rungs) {
  BenchLadder ladder;
  ladder.name = name;
  for (const BenchRung& r : rungs) ladder.results.emplace_back().rung = r;
  return ladder;
}

}  // namespace

BenchLadders runLadders(const BenchPlan& plan) {
  BenchLadders out{emptyLadder("scene", sceneRungs()), emptyLadder("response", responseRungs())};
  for (const auto& run : plan.sceneRuns) out.scene.results[run.rung].samples.emplace_back();
  for (const auto& run : plan.responseRuns) out.response.results[run.rung].samples.emplace_back();
  SampleLog log;
  runSceneLadder(plan, out.scene, log);
  log.restart();
  runResponseLadder(plan, out.response, log);
  judgeLadder(out.scene);
  judgeLadder(out.response);
  for (const BenchLadder* l : {&out.scene, &out.response}) {
    for (const BenchResult& r : l->results) {
      if (r.failed) out.anyFailed = true;
      for (const BenchSample& sample : r.samples) {
        out.simulated += sample.simulated;
        ++out.samples;
      }
    }
  }
  return out;
}

}  // namespace granudamp

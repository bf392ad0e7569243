#include "bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "case_loader.hpp"
#include "code_version.hpp"
#include "parallel_for.hpp"
#include "plot.hpp"
#include "result_json.hpp"
#include "simulation.hpp"
#include "simulation_error.hpp"
#include "study_plan.hpp"
#include "study_report.hpp"
#include "study_runner.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Scales both contact stiffnesses of the scene (a bench key, expanded before loading).
constexpr const char* kStiffnessScale = "stiffness_scale";

BenchRung rung(std::string group, std::string label, json set, std::string preset = "",
               bool reference = false) {
  return {std::move(group), std::move(label), std::move(set), std::move(preset), reference};
}

}  // namespace

const std::vector<BenchRung>& sceneRungs() {
  // The reference resolves each contact with 100 steps. The time-step rungs change the step;
  // the softer-contact rungs the stiffness and the step (the point of softer springs); the
  // others one thing from the paper preset's 50 steps per contact.
  static const std::vector<BenchRung> rungs = [] {
    std::vector<BenchRung> r;
    r.push_back(rung("reference", "100 steps/contact", {{"time.steps_per_contact", 100}}, "", true));
    for (const int spc : {50, 35, 25, 16, 12, 10}) {
      r.push_back(rung("time step", std::to_string(spc) + " steps/contact",
                   {{"time.steps_per_contact", spc}},
                   spc == 50 ? "paper" : spc == 12 ? "preview" : ""));
    }
    for (const double scale : {0.3, 0.1, 0.03}) {
      char label[64];
      std::snprintf(label, sizeof label, "stiffness x %g, 25 steps/contact", scale);
      r.push_back(rung("softer contacts", label,
                   {{kStiffnessScale, scale}, {"time.steps_per_contact", 25}}));
    }
    r.push_back(rung("softer contacts", "stiffness x 0.1, 12 steps/contact",
                 {{kStiffnessScale, 0.1}, {"time.steps_per_contact", 12}}));
    const json paper = {{"time.steps_per_contact", 50}};
    const auto withPaper = [&](json set) {
      set.update(paper);
      return set;
    };
    r.push_back(rung("model terms", "no rotation", withPaper({{"contact.rotation", false}})));
    r.push_back(rung("model terms", "sliding law (eq. 9)", withPaper({{"contact.tangential", "sliding"}})));
    r.push_back(rung("model terms", "frictionless", withPaper({{"contact.friction", 0.0}})));
    r.push_back(rung("model terms", "no normal damping (e = 1)", withPaper({{"contact.alpha", 0.0}})));
    for (const double skin : {0.05, 0.5, 1.0}) {
      char label[48];
      std::snprintf(label, sizeof label, "skin %g r", skin);
      r.push_back(rung("neighbour skin", label, withPaper({{"neighbor.skin_ratio", skin}})));
    }
    return r;
  }();
  return rungs;
}

const std::vector<BenchRung>& responseRungs() {
  static const std::vector<BenchRung> rungs = {
      rung("reference", "paper", {{"fidelity", "paper"}}, "paper", true),
      rung("continuation", "paper, no continuation",
       {{"fidelity", "paper"}, {"continuation.enabled", false}}),
      rung("time step", "paper criterion, 25 steps/contact",
       {{"fidelity", "paper"}, {"time.steps_per_contact", 25}}),
      rung("time step", "paper criterion, 12 steps/contact",
       {{"fidelity", "paper"}, {"time.steps_per_contact", 12}}),
      rung("steady state", "preview criterion, 50 steps/contact",
       {{"fidelity", "preview"}, {"time.steps_per_contact", 50}}),
      rung("steady state", "preview, tolerance 3% (the preset before this bench)",
       {{"fidelity", "preview"}, {"steady_state.tolerance", 0.03}}),
      rung("preset", "preview", {{"fidelity", "preview"}}, "preview"),
      rung("continuation", "preview, no continuation",
       {{"fidelity", "preview"}, {"continuation.enabled", false}}),
  };
  return rungs;
}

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

// A scene rung's case keys, with the stiffness scale turned into the scaled stiffnesses.
json sceneSettings(const BenchRung& rung, const DerivedValues& reference) {
  json set = rung.set;
  if (set.contains(kStiffnessScale)) {
    const double scale = set[kStiffnessScale].get<double>();
    set.erase(kStiffnessScale);
    set["contact.stiffness_particle"] = scale * reference.stiffnessParticle;
    set["contact.stiffness_wall"] = scale * reference.stiffnessWall;
  }
  return set;
}

const std::vector<const char*> kQuickScene = {"time.settle=0.02", "time.duration=0.2",
                                              "time.window=0.18"};
const std::vector<const char*> kQuickResponse = {"x.values=[11.25]", "steady_state.max_time=0.3",
                                                 "time.settle=0.02"};

const std::vector<const char*> kSceneRecordKeys = {"rms_displacement", "wall_seconds",
                                                   "particle_steps"};

BenchSample runSceneSample(const BenchOptions& options, const LoadedCase& loaded, int seed) {
  BenchSample s;
  s.seed = seed;
  const fs::path file =
      fs::path(options.outDir) / "scene" / (contentKey({{"bench", "scene"}, {"case", loaded.resolved}}) + ".json");
  json record;
  if (fs::exists(file)) {
    try {
      record = readJsonFile(file.string());
    } catch (const CaseError&) {
      record = json();  // damaged: run it again
    }
  }
  const bool complete = std::all_of(
      kSceneRecordKeys.begin(), kSceneRecordKeys.end(),
      [&](const char* key) { return record.contains(key) && record[key].is_number(); });
  if (!complete) {
    try {
      const RunResult r = runSimulation(loaded.scene);
      record = {{"rms_displacement", r.rmsDisplacement},
                {"wall_seconds", r.wallSeconds},
                {"particle_steps", static_cast<double>(r.particleCount) *
                                       static_cast<double>(r.settleSteps + r.excitedSteps)},
                {"time_step", r.timeStep},
                {"energy_balance_error", r.balance.relativeError},
                {"max_overlap_ratio", r.maxOverlapRatio}};
      writeFileAtomically(file.string(), record.dump(1) + "\n");
      s.simulated = 1;
    } catch (const SimulationError& e) {
      s.failure = e.what();
      return s;
    }
  }
  s.values = {record["rms_displacement"].get<double>()};
  s.seconds = record["wall_seconds"].get<double>();
  s.particleSteps = record["particle_steps"].get<double>();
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
    const json& r = p->outcome;
    s.values.push_back(r["rms_displacement"].get<double>());
    s.seconds += r["wall_seconds"].get<double>();
    s.particleSteps += r["particle_count"].get<double>() * r["steps"].get<double>();
    s.converged = s.converged && r["converged"].get<bool>();
  }
  return s;
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// Per value: mean over the seeds that ran, and the relative standard error of that mean.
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
  std::vector<double> spreads;
  for (std::size_t v = 0; v < values; ++v) {
    std::vector<double> column;
    for (const BenchSample* s : ok) column.push_back(s->values[v]);
    const double m = mean(column);
    double var = 0.0;
    for (const double c : column) var += (c - m) * (c - m);
    const double n = static_cast<double>(column.size());
    r.mean[v] = m;
    spreads.push_back(n > 1 && m > 0.0 ? std::sqrt(var / (n - 1.0) / n) / m : 0.0);
  }
  r.spread = mean(spreads);
  double seconds = 0.0, steps = 0.0;
  for (const BenchSample* s : ok) {
    seconds += s->seconds;
    steps += s->particleSteps;
  }
  r.seconds = seconds / static_cast<double>(ok.size());
  r.particleStepsPerSecond = seconds > 0.0 ? steps / seconds : 0.0;
}

std::size_t argmax(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

}  // namespace

void judgeLadder(BenchLadder& ladder) {
  for (BenchResult& r : ladder.results) summarize(r);
  const BenchResult& ref = ladder.results.front();
  for (BenchResult& r : ladder.results) {
    r.judged = !r.failed && !ref.failed && r.mean.size() == ref.mean.size() &&
               (ladder.x.empty() || ladder.x.size() == ref.mean.size());
    if (!r.judged) continue;
    std::vector<double> deviations;
    for (std::size_t v = 0; v < r.mean.size(); ++v) {
      deviations.push_back(std::abs(r.mean[v] - ref.mean[v]) / ref.mean[v]);
    }
    r.curveError = mean(deviations);
    const std::size_t peak = argmax(r.mean), refPeak = argmax(ref.mean);
    r.peakError = std::abs(r.mean[peak] - ref.mean[refPeak]) / ref.mean[refPeak];
    if (!ladder.x.empty()) {
      r.peakFrequency = ladder.x[peak];
      r.peakFrequencyError = std::abs(ladder.x[peak] - ladder.x[refPeak]);
    }
    // The response's figures of merit are its peaks (Figs. 7-9), so the peak counts too.
    r.error = ladder.x.empty() ? r.curveError : std::max(r.curveError, r.peakError);
    r.uncertainty = &r == &ref ? r.spread : std::hypot(r.spread, ref.spread);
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

json ladderJson(const BenchLadder& ladder) {
  json rungs = json::array();
  for (const BenchResult& r : ladder.results) {
    json samples = json::array();
    for (const BenchSample& s : r.samples) {
      json j = {{"seed", s.seed}, {"seconds", s.seconds}};
      if (!s.failure.empty()) {
        j["error"] = s.failure;
      } else if (ladder.x.empty()) {
        j["rms_displacement"] = s.values.front();
      } else {
        j["rms_displacement"] = s.values;
        j["converged"] = s.converged;
      }
      samples.push_back(std::move(j));
    }
    json j = {{"group", r.rung.group},
              {"label", r.rung.label},
              {"set", r.rung.set},
              {"reference", r.rung.reference},
              {"preset", r.rung.preset.empty() ? json() : json(r.rung.preset)},
              {"failed", r.failed},
              {"seconds", r.seconds},
              {"particle_steps_per_second", r.particleStepsPerSecond},
              {"judged", r.judged},
              {"error", r.judged ? json(r.error) : json()},
              {"uncertainty", r.judged ? json(r.uncertainty) : json()},
              {"spread", r.spread},
              {"pareto", r.pareto},
              {"samples", samples}};
    if (ladder.x.empty()) {
      j["rms_displacement"] = r.mean.empty() ? json() : json(r.mean.front());
    } else {
      j["rms_displacement"] = r.mean;
      j["curve_error"] = r.curveError;
      j["peak_error"] = r.peakError;
      j["peak_frequency"] = r.peakFrequency;
      j["peak_frequency_error"] = r.peakFrequencyError;
    }
    rungs.push_back(std::move(j));
  }
  json out = {{"rungs", rungs}};
  if (!ladder.x.empty()) out["x"] = ladder.x;
  for (const double tol : {0.01, 0.05}) {
    const int k = cheapestWithin(ladder, tol);
    out[tol == 0.01 ? "cheapest_within_1_percent" : "cheapest_within_5_percent"] =
        k < 0 ? json() : json(ladder.results[k].rung.label);
  }
  return out;
}

namespace {

void plotLadder(const BenchLadder& ladder, const std::string& title, const std::string& dir) {
  constexpr double kFloor = 5e-4;  // errors below 0.05% sit on the axis (far below the spread)
  PlotSpec spec;
  spec.title = title;
  spec.xLabel = ladder.x.empty() ? "simulation time per run [s, one core]"
                                 : "simulation time per curve [s, one core]";
  spec.yLabel = "error [%]";
  spec.xLog = spec.yLog = true;
  std::vector<std::string> groups;
  double tMin = INFINITY, tMax = 0.0, eMax = 0.0;
  for (const BenchResult& r : ladder.results) {
    if (!r.judged) continue;
    if (std::find(groups.begin(), groups.end(), r.rung.group) == groups.end()) {
      groups.push_back(r.rung.group);
    }
    tMin = std::min(tMin, r.seconds);
    tMax = std::max(tMax, r.seconds);
    eMax = std::max(eMax, r.error);
  }
  if (groups.empty()) return;
  const auto percent = [&](double e) { return 100.0 * std::max(e, kFloor); };
  for (const std::string& g : groups) {
    PlotSeries s;
    s.label = g == "reference" ? "reference (error 0)" : g;
    s.pointsOnly = true;
    for (const BenchResult& r : ladder.results) {
      if (!r.judged || r.rung.group != g) continue;
      s.x.push_back(r.seconds);
      s.y.push_back(percent(r.error));
      if (!r.rung.preset.empty()) spec.labels.push_back({r.seconds, percent(r.error), r.rung.preset + " preset"});
    }
    spec.series.push_back(std::move(s));
  }
  std::vector<const BenchResult*> front;
  for (const BenchResult& r : ladder.results) {
    if (r.pareto) front.push_back(&r);
  }
  std::sort(front.begin(), front.end(),
            [](const BenchResult* a, const BenchResult* b) { return a->seconds < b->seconds; });
  PlotSeries pareto;
  pareto.label = "Pareto front";
  pareto.lineOnly = true;
  for (const BenchResult* r : front) {
    pareto.x.push_back(r->seconds);
    pareto.y.push_back(percent(r->error));
  }
  spec.series.push_back(std::move(pareto));
  const BenchResult& ref = ladder.results.front();
  spec.xMin = tMin / 1.5;
  spec.xMax = tMax * 1.5;
  PlotSeries noise;
  noise.label = "reference spread";
  noise.lineOnly = true;
  noise.dashed = true;
  noise.x = {spec.xMin, spec.xMax};
  noise.y = {percent(ref.spread), percent(ref.spread)};
  spec.series.push_back(std::move(noise));
  spec.yMin = 100.0 * kFloor / 2.0;
  spec.yMax = std::max(percent(eMax), percent(ref.spread)) * 2.0;
  spec.note = "reference: " + ref.rung.label + "; errors below 0.05% drawn at 0.05%";
  renderPlot(spec, dir, "bench_" + ladder.name);
}

void printLadder(const BenchLadder& ladder) {
  std::printf("\n%s ladder (%zu values, error against '%s'):\n", ladder.name.c_str(),
              ladder.results.front().mean.size(), ladder.results.front().rung.label.c_str());
  std::printf("  %-52s %10s %12s %9s %9s %s\n", "rung", "seconds", "p-steps/s", "error%", "+-%", "");
  for (const BenchResult& r : ladder.results) {
    if (!r.judged) {
      std::printf("  %-52s %s\n", r.rung.label.c_str(),
                  r.failed ? "failed" : "not judged (the reference failed)");
      continue;
    }
    std::printf("  %-52s %10.2f %12.3g %9.2f %9.2f %s%s\n", r.rung.label.c_str(), r.seconds,
                r.particleStepsPerSecond, 100.0 * r.error, 100.0 * r.uncertainty,
                r.pareto ? "pareto " : "", r.rung.preset.empty() ? "" : ("[" + r.rung.preset + "]").c_str());
  }
  for (const double tol : {0.01, 0.05}) {
    const int k = cheapestWithin(ladder, tol);
    std::printf("  cheapest within %.0f%%: %s\n", 100.0 * tol,
                k < 0 ? "none" : ladder.results[k].rung.label.c_str());
  }
}

}  // namespace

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
                                 sceneSettings(sceneRungs()[k], plan.referenceScene.derived),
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

int runBench(const BenchPlan& plan) {
  const BenchOptions& options = plan.options;
  BenchLadder scene, response;
  scene.name = "scene";
  response.name = "response";
  for (const BenchRung& r : sceneRungs()) scene.results.emplace_back().rung = r;
  for (const BenchRung& r : responseRungs()) response.results.emplace_back().rung = r;
  for (const auto& run : plan.sceneRuns) scene.results[run.rung].samples.emplace_back();
  for (const auto& run : plan.responseRuns) response.results[run.rung].samples.emplace_back();
  fs::create_directories(fs::path(options.outDir) / "scene");

  std::mutex print;
  int done = 0;
  // Stores a finished sample and logs it (under the lock: several threads finish at once).
  const auto record = [&](BenchLadder& ladder, int rung, int slot, int seed, std::size_t total,
                          BenchSample s) {
    std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "bench %s %d/%zu: %s, seed %d: %s\n", ladder.name.c_str(), ++done,
                 total, ladder.results[rung].rung.label.c_str(), seed,
                 s.failure.empty() ? (std::to_string(s.seconds) + " s").c_str() : s.failure.c_str());
    ladder.results[rung].samples[slot] = std::move(s);
  };
  // Costliest first, so that the pool does not end on one long run.
  std::vector<const BenchPlan::SceneRun*> order;
  for (const auto& run : plan.sceneRuns) order.push_back(&run);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    return a->loaded.scene.time.step < b->loaded.scene.time.step;
  });
  parallelFor(static_cast<int>(order.size()), options.jobs, [&](int k) {
    const BenchPlan::SceneRun& run = *order[k];
    record(scene, run.rung, run.slot, run.seed, order.size(),
           runSceneSample(options, run.loaded, run.seed));
  });

  done = 0;
  std::vector<std::vector<double>> xs(plan.responseRuns.size());
  parallelFor(static_cast<int>(plan.responseRuns.size()), options.jobs, [&](int k) {
    const BenchPlan::ResponseRun& run = plan.responseRuns[k];
    record(response, run.rung, run.slot, run.seed, plan.responseRuns.size(),
           runResponseSample(options, run.plan, run.seed, xs[k]));
  });
  // Every rung sweeps the same x values (the study's); the first that ran gives them.
  for (const std::vector<double>& x : xs) {
    if (!x.empty()) {
      response.x = x;
      break;
    }
  }

  judgeLadder(scene);
  judgeLadder(response);
  int simulated = 0, samples = 0;
  for (const BenchLadder* l : {&scene, &response}) {
    for (const BenchResult& r : l->results) {
      for (const BenchSample& sample : r.samples) {
        simulated += sample.simulated;
        ++samples;
      }
    }
  }
  printLadder(scene);
  printLadder(response);

  int status = 0;
  for (const BenchLadder* l : {&scene, &response}) {
    for (const BenchResult& r : l->results) {
      if (r.failed) status = 1;
    }
  }
  json scenePng = "bench_scene.png", responsePng = "bench_response.png";
  try {
    plotLadder(scene, "Speed against error (against the reference): one run of " + fs::path(options.sceneCase).filename().string(),
               options.outDir);
    plotLadder(response, "Speed against error (against the reference): frequency response " +
                             fs::path(options.responseStudy).filename().string(),
               options.outDir);
  } catch (const PlotError& e) {
    std::cerr << "granudamp: no plots: " << e.what() << "\n";
    scenePng = responsePng = json();
    status = 1;
  }
  json report = {
      {"granudamp_version", GRANUDAMP_CODE_VERSION},
      {"machine", machineJson()},
      {"jobs", options.jobs},
      {"quick", options.quick},
      {"scene_case", options.sceneCase},
      {"response_study", options.responseStudy},
      {"overrides", options.overrides},
      {"scene", ladderJson(scene)},
      {"response", ladderJson(response)},
      {"precision",
       "double only: a single-precision position loses the per-step motion of slow particles "
       "(float resolves 3e-9 m at 5 cm; v dt is 2e-9 m at 1 mm/s and dt = 2 us)"},
  };
  report["scene"]["case"] = plan.referenceScene.resolved;
  report["scene"]["png"] = scenePng;
  report["response"]["png"] = responsePng;
  writeFileAtomically((fs::path(options.outDir) / "bench.json").string(), report.dump(1) + "\n");
  std::printf("%d rung-seeds, %d runs or points simulated (the rest reused); wrote %s\n",
              samples, simulated, (fs::path(options.outDir) / "bench.json").c_str());
  return status;
}

}  // namespace granudamp

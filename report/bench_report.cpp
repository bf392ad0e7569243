#include "bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "code_version.hpp"
#include "file_io.hpp"
#include "interval.hpp"
#include "plot.hpp"
#include "study_report.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

json ladderJson(const BenchLadder& ladder) {
  json rungs = json::array();
  for (const BenchResult& r : ladder.results) {
    json samples = json::array();
    for (const BenchSample& s : r.samples) {
      json j = {{"seed", s.seed}, {"seconds", s.seconds}};
      if (!s.failure.empty()) {
        j["error"] = s.failure;
      } else if (ladder.x.empty()) {
        j["rms_displacement"] = s.values.front().value;
        j["rms_ci_low"] = s.values.front().low;
        j["rms_ci_high"] = s.values.front().high;
      } else {
        json y = json::array(), low = json::array(), high = json::array();
        for (const Interval& v : s.values) {
          y.push_back(v.value);
          low.push_back(v.low);
          high.push_back(v.high);
        }
        j["rms_displacement"] = y;
        j["rms_ci_low"] = low;
        j["rms_ci_high"] = high;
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
              {"resolved", r.judged && r.resolved},
              {"relative_half_width", r.relativeHalfWidth},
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
  for (const double tol : kBenchTolerances) {
    const int k = cheapestWithin(ladder, tol);
    out["cheapest_within_" + std::to_string(std::lround(100.0 * tol)) + "_percent"] =
        k < 0 ? json() : json(ladder.results[k].rung.label);
  }
  return out;
}

namespace {

// Errors below 0.05% sit on the axis (far below the intervals).
constexpr double kErrorFloor = 5e-4;

// An error as the plot draws it: in per cent, on the floor when below it.
double plottedPercent(double error) { return 100.0 * std::max(error, kErrorFloor); }

// The groups of the judged rungs, in the ladder's order.
std::vector<std::string> judgedGroups(const BenchLadder& ladder) {
  std::vector<std::string> groups;
  for (const BenchResult& r : ladder.results) {
    if (r.judged && std::find(groups.begin(), groups.end(), r.rung.group) == groups.end()) {
      groups.push_back(r.rung.group);
    }
  }
  return groups;
}

// One group's judged rungs with their errors' intervals; a rung named by a preset gets a label
// in `labels`.
PlotSeries groupSeries(const BenchLadder& ladder, const std::string& group,
                       std::vector<PlotLabel>& labels) {
  PlotSeries s;
  s.label = group == "reference" ? "reference (error 0)" : group;
  s.pointsOnly = true;
  for (const BenchResult& r : ladder.results) {
    if (!r.judged || r.rung.group != group) continue;
    s.x.push_back(r.seconds);
    s.y.push_back(plottedPercent(r.error));
    s.yLow.push_back(plottedPercent(r.error - r.uncertainty));
    s.yHigh.push_back(plottedPercent(r.error + r.uncertainty));
    if (!r.rung.preset.empty()) {
      labels.push_back({r.seconds, plottedPercent(r.error), r.rung.preset + " preset"});
    }
  }
  return s;
}

PlotSeries paretoSeries(const BenchLadder& ladder) {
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
    pareto.y.push_back(plottedPercent(r->error));
  }
  return pareto;
}

// The reference's relative half-width across the plot: errors below it are noise. The
// ladders' intervals are at the default level (bench_ladders.cpp).
PlotSeries referenceNoise(const BenchResult& reference, double xMin, double xMax) {
  PlotSeries noise;
  noise.label = "reference's interval (" + confidenceLabel(kConfidence) + ", half-width)";
  noise.lineOnly = true;
  noise.dashed = true;
  noise.x = {xMin, xMax};
  const double level = plottedPercent(reference.relativeHalfWidth);
  noise.y = {level, level};
  return noise;
}

void plotLadder(const BenchLadder& ladder, const std::string& title, const std::string& dir) {
  const std::vector<std::string> groups = judgedGroups(ladder);
  if (groups.empty()) return;
  double tMin = INFINITY, tMax = 0.0, eMax = 0.0;
  for (const BenchResult& r : ladder.results) {
    if (!r.judged) continue;
    tMin = std::min(tMin, r.seconds);
    tMax = std::max(tMax, r.seconds);
    eMax = std::max(eMax, r.error);
  }
  PlotSpec spec;
  spec.title = title;
  spec.xLabel = ladder.x.empty() ? "simulation time per run [s, one core]"
                                 : "simulation time per curve [s, one core]";
  spec.yLabel = "error [%]";
  spec.xLog = spec.yLog = true;
  for (const std::string& g : groups) spec.series.push_back(groupSeries(ladder, g, spec.labels));
  spec.series.push_back(paretoSeries(ladder));
  const BenchResult& ref = ladder.results.front();
  spec.xMin = tMin / 1.5;
  spec.xMax = tMax * 1.5;
  spec.series.push_back(referenceNoise(ref, spec.xMin, spec.xMax));
  spec.yMin = 100.0 * kErrorFloor / 2.0;
  spec.yMax = std::max(plottedPercent(eMax), plottedPercent(ref.relativeHalfWidth)) * 2.0;
  spec.note = "reference: " + ref.rung.label + "; bars: the error's " +
              confidenceLabel(kConfidence) + " interval; errors below 0.05% drawn at 0.05%";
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
    std::printf("  %-52s %10.2f %12.3g %9.2f %9.2f %s%s%s\n", r.rung.label.c_str(), r.seconds,
                r.particleStepsPerSecond, 100.0 * r.error, 100.0 * r.uncertainty,
                r.resolved ? "differs " : "", r.pareto ? "pareto " : "", r.rung.preset.empty() ? "" : ("[" + r.rung.preset + "]").c_str());
  }
  for (const double tol : kBenchTolerances) {
    const int k = cheapestWithin(ladder, tol);
    std::printf("  cheapest within %.0f%%: %s\n", 100.0 * tol,
                k < 0 ? "none" : ladder.results[k].rung.label.c_str());
  }
}

}  // namespace


namespace {

// Both ladders' time-against-error plots; false when gnuplot failed.
bool plotLadders(const BenchPlan& plan, const BenchLadders& ladders) {
  const BenchOptions& options = plan.options;
  try {
    plotLadder(ladders.scene, "Speed against error (against the reference): one run of " + fs::path(options.sceneCase).filename().string(),
               options.outDir);
    plotLadder(ladders.response, "Speed against error (against the reference): frequency response " +
                             fs::path(options.responseStudy).filename().string(),
               options.outDir);
  } catch (const PlotError& e) {
    std::cerr << "granudamp: no plots: " << e.what() << "\n";
    return false;
  }
  return true;
}

json benchReportJson(const BenchPlan& plan, const BenchLadders& ladders, bool plotted) {
  const BenchOptions& options = plan.options;
  json report = {
      {"granudamp_version", GRANUDAMP_CODE_VERSION},
      {"machine", machineJson()},
      {"jobs", options.jobs},
      {"quick", options.quick},
      {"scene_case", options.sceneCase},
      {"response_study", options.responseStudy},
      {"overrides", options.overrides},
      {"scene", ladderJson(ladders.scene)},
      {"response", ladderJson(ladders.response)},
      {"precision",
       "double only: a single-precision position loses the per-step motion of slow particles "
       "(float resolves 3e-9 m at 5 cm; v dt is 2e-9 m at 1 mm/s and dt = 2 us)"},
  };
  report["scene"]["case"] = plan.referenceScene.resolved;
  report["scene"]["png"] = plotted ? json("bench_scene.png") : json();
  report["response"]["png"] = plotted ? json("bench_response.png") : json();
  return report;
}

}  // namespace

int reportBench(const BenchPlan& plan, const BenchLadders& ladders) {
  printLadder(ladders.scene);
  printLadder(ladders.response);
  const bool plotted = plotLadders(plan, ladders);
  const fs::path file = fs::path(plan.options.outDir) / "bench.json";
  writeFileAtomically(file.string(), benchReportJson(plan, ladders, plotted).dump(1) + "\n");
  std::printf("%d rung-seeds, %d runs or points simulated (the rest reused); wrote %s\n",
              ladders.samples, ladders.simulated, file.c_str());
  return ladders.anyFailed || !plotted ? 1 : 0;
}

}  // namespace granudamp

#pragma once
// The speed-against-error report (`granudamp bench`): two ladders of fidelity options, each
// rung run on several seeds and compared with the finest rung (the reference), its error
// judged against the combined confidence interval of rung and reference.
//  - scene: fixed-time runs of one case (cases/bench_scene.json: Table 1 near resonance), so
//    that rungs differ only in integration and model (time step, stiffness, tangential law,
//    rotation, neighbour skin); the error is that of the measured r.m.s.
//  - response: one frequency response (cases/bench_response.json: Fig. 5(a), lambda = 0.092,
//    around the peak) run as a study, so that the steady-state criterion and continuation
//    count too; the error is the larger of the curve's mean error and the peak's.
// Finished runs are cached under DIR (a killed bench resumes). What a person reads (bench.json,
// the plots, the table) is written by report/bench_report.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "output_analysis.hpp"
#include "study_plan.hpp"

namespace granudamp {

struct BenchOptions {
  std::string outDir;
  std::string sceneCase;               // case file of the scene ladder
  std::string responseStudy;           // study file of the response ladder
  std::vector<std::string> overrides;  // case keys (PATH=VALUE) for both
  int jobs = 1;
  bool quick = false;  // short runs on two seeds: every rung in about a minute (tests, CI)
};

struct BenchRung {
  std::string group, label;
  nlohmann::json set;   // dotted key -> value, over the ladder's file
  std::string preset;   // "preview" or "paper" when this rung is that preset's setting
  bool reference = false;
};

// The rungs of each ladder, reference first.
const std::vector<BenchRung>& sceneRungs();
const std::vector<BenchRung>& responseRungs();

struct BenchSample {  // one seed of one rung
  int seed = 0;
  // scene: {the r.m.s. over the window}; response: the curve's r.m.s. at each x; each with
  // its interval, as the run reported it
  std::vector<Interval> values;
  double seconds = 0.0;        // simulation time on one core (response: sum over its points)
  double particleSteps = 0.0;
  bool converged = true;       // response: every point steady
  std::string failure;         // non-empty: the run failed (instability), with the diagnosis
  int simulated = 0;           // runs (scene) or points (response) computed now, not reused
};

struct BenchResult {
  BenchRung rung;
  std::vector<BenchSample> samples;
  std::vector<double> mean;       // per value, the seeds pooled
  std::vector<double> halfWidth;  // per value, of the pooled interval (m)
  double relativeHalfWidth = 0.0; // over the mean, averaged over values
  double error = 0.0;           // relative, against the reference (see the file comment)
  // Relative, of the error at kConfidence: the rung's and the reference's half-widths combined
  // in quadrature (for the curve, averaged over its values like the error). A response's
  // error is the larger of curve and peak error, and error + uncertainty the larger of their
  // bounds.
  double uncertainty = 0.0;
  bool resolved = false;  // the curve's or the peak's error exceeds its uncertainty
  double curveError = 0.0, peakError = 0.0, peakFrequencyError = 0.0;  // response only (Hz)
  double peakFrequency = 0.0;   // response: where the mean curve peaks
  double seconds = 0.0;         // mean over seeds
  double particleStepsPerSecond = 0.0;
  bool pareto = false;          // no other rung is both faster and more accurate
  bool failed = false;
  bool judged = false;          // compared with the reference (false: it or the reference failed)
};

struct BenchLadder {
  std::string name;  // "scene" or "response"
  std::vector<double> x;  // response: the frequencies
  std::vector<BenchResult> results;  // reference first
};

// Fills error, uncertainty, pareto from samples (reference = results[0]).
void judgeLadder(BenchLadder& ladder);
// The fastest rung whose error bound (error + uncertainty) is within `tolerance`; -1: none.
int cheapestWithin(const BenchLadder& ladder, double tolerance);
// The tolerances the report names the cheapest rung for: 3% is what `preview` must keep of
// `paper` on the response (docs/benchmarks.md).
inline constexpr double kBenchTolerances[] = {0.01, 0.03, 0.05};

// Every run of a bench, loaded and checked.
struct BenchPlan {
  BenchOptions options;
  LoadedCase referenceScene;  // the scene ladder's case with --set
  struct SceneRun {
    int rung, slot, seed;
    LoadedCase loaded;
  };
  struct ResponseRun {
    int rung, slot, seed;
    StudyPlan plan;
  };
  std::vector<SceneRun> sceneRuns;
  std::vector<ResponseRun> responseRuns;
};

// Loads every rung's case and study before anything is written; throws CaseError (exit 2)
// on bad input, including --set of a key that a ladder sets itself.
BenchPlan planBench(const BenchOptions& options);

struct BenchLadders {
  BenchLadder scene, response;  // judged
  int samples = 0;              // rung-seeds
  int simulated = 0;            // of their runs or points, those computed now (not reused)
  bool anyFailed = false;
};

// Runs every rung-seed of both ladders (reusing what DIR holds) and judges the rungs.
BenchLadders runLadders(const BenchPlan& plan);

}  // namespace granudamp

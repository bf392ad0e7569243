#include "design_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granudamp {

using nlohmann::json;

namespace {

constexpr int kSurrogateGrid = 41;
// "Within this of the best": the designs the surrogate cannot tell from it by more.
constexpr double kNearBest = 0.03;

json evaluationJson(const DesignEvaluation& e) {
  json j = e.settings;
  j["objective"] = e.peak.rms.value;
  j["objective_ci_low"] = e.peak.rms.low;
  j["objective_ci_high"] = e.peak.rms.high;
  j["peak_frequency"] = e.peak.frequency;
  j["peak_frequency_low"] = e.peak.frequencyLow;
  j["peak_frequency_high"] = e.peak.frequencyHigh;
  j["converged"] = e.peak.converged;
  j["multistable"] = e.peak.multistable;
  j["points"] = e.points;
  j["runs_reused"] = e.reused;
  j["core_seconds"] = e.coreSeconds;
  return j;
}

// The surrogate along axis a (the others at the best design), and the range of that axis
// whose predicted objective is within kNearBest of the best's (continuous axes).
json surrogateAlong(const DesignPlan& plan, const Surrogate& s, const std::vector<double>& best,
                    std::size_t a, double bestMean, json& nearBest) {
  const DesignAxis& axis = plan.axes[a];
  std::vector<double> values = axis.levels;
  if (!axis.discrete()) {
    for (int k = 0; k < kSurrogateGrid; ++k) {
      values.push_back(axis.low + (axis.high - axis.low) * k / (kSurrogateGrid - 1));
    }
  }
  json out = {{"x", json::array()}, {"mean", json::array()}, {"sd", json::array()}};
  std::vector<bool> near;
  for (const double v : values) {
    std::vector<double> x = best;
    x[a] = v;
    const Prediction p = s.predict(x);
    out["x"].push_back(axis.categorical ? json(plan.labels[a][static_cast<std::size_t>(v)]) : json(v));
    out["mean"].push_back(p.mean);
    out["sd"].push_back(p.sd);
    near.push_back(p.mean <= bestMean * (1.0 + kNearBest));
  }
  if (!axis.discrete()) {
    // The contiguous run of near points around the grid point closest to the best.
    std::size_t at = 0;
    for (std::size_t k = 1; k < values.size(); ++k) {
      if (std::abs(values[k] - best[a]) < std::abs(values[at] - best[a])) at = k;
    }
    std::size_t low = at, high = at;
    while (low > 0 && near[low - 1]) --low;
    while (high + 1 < values.size() && near[high + 1]) ++high;
    nearBest[axis.key] = {values[low], values[high]};
  }
  return out;
}

// Each design variable: its key, and its levels (by name when categorical) or its range.
json variablesJson(const DesignPlan& plan) {
  json variables = json::array();
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    const DesignAxis& axis = plan.axes[a];
    json v = {{"key", axis.key}};
    if (axis.categorical) {
      v["levels"] = plan.labels[a];
    } else if (axis.discrete()) {
      v["levels"] = axis.levels;
    } else {
      v["from"] = axis.low;
      v["to"] = axis.high;
    }
    variables.push_back(v);
  }
  return variables;
}

// The best design's evaluation with the surrogate's prediction there, the ranges near it
// (`nearBest`, surrogateAlong's) and, for a peak under base excitation, its equivalent damping.
json bestJson(const DesignPlan& plan, const DesignOutcome& outcome, const json& nearBest) {
  const DesignEvaluation& best = outcome.evaluations[outcome.best.index];
  json b = evaluationJson(best);
  b["surrogate_mean"] = outcome.best.prediction.mean;
  b["surrogate_sd"] = outcome.best.prediction.sd;
  b["within_3_percent"] = nearBest;
  const json& base = plan.baseCase;
  const bool baseMode = base.value("/excitation/mode"_json_pointer, std::string("base")) == "base";
  if (plan.objective == DesignObjective::Peak && baseMode &&
      base.contains("/excitation/amplitude"_json_pointer)) {
    const double zeta = equivalentDampingRatio(
        best.peak.rms.value, base["/excitation/amplitude"_json_pointer].get<double>());
    b["equivalent_damping_ratio"] = std::isnan(zeta) ? json() : json(zeta);
  }
  return b;
}

}  // namespace

double equivalentDampingRatio(double peakRms, double amplitude) {
  // Base excitation: |X/U|^2 = (1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2), largest at
  // r^2 = (sqrt(1 + 8 z^2) - 1) / (4 z^2); it falls as z grows, so bisect on z.
  const auto peakTransmissibility = [](double z) {
    const double r2 = (std::sqrt(1.0 + 8.0 * z * z) - 1.0) / (4.0 * z * z);
    const double d = 4.0 * z * z * r2;
    return std::sqrt((1.0 + d) / ((1.0 - r2) * (1.0 - r2) + d));
  };
  const double target = std::sqrt(2.0) * peakRms / amplitude;
  double low = 1e-6, high = 10.0;
  if (!(target < peakTransmissibility(low)) || !(target > peakTransmissibility(high))) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (low + high);
    (peakTransmissibility(mid) > target ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

json designReportJson(const DesignPlan& plan, const DesignOutcome& outcome) {
  json j;
  j["title"] = plan.title;
  j["design_file"] = plan.source;
  j["objective"] = plan.objective == DesignObjective::Peak ? "peak" : "band_rms";
  j["variables"] = variablesJson(plan);
  j["fixed"] = plan.fixed;
  j["evaluations"] = json::array();
  for (const DesignEvaluation& e : outcome.evaluations) j["evaluations"].push_back(evaluationJson(e));
  // Points (a frequency of a design) count what the search spent, from the cache or not;
  // runs (a point's independent starts) what this invocation simulated and read back.
  j["points_simulated"] = outcome.points;
  j["runs_simulated"] = outcome.ran;
  j["runs_reused"] = outcome.reused;
  j["core_seconds"] = outcome.coreSeconds;
  j["budget"] = {{"points", plan.budgetPoints == 0 ? json() : json(plan.budgetPoints)},
                 {"points_used", outcome.points},
                 {"core_seconds", plan.budgetCoreSeconds == 0.0 ? json() : json(plan.budgetCoreSeconds)},
                 {"core_seconds_used", outcome.coreSeconds}};
  j["stopped"] = outcome.converged ? "expected improvement below the objective's uncertainty"
                 : outcome.failures.empty() ? "budget spent"
                                            : "a point failed";
  j["failures"] = outcome.failures;
  j["wall_seconds"] = outcome.wallSeconds;
  if (outcome.evaluations.empty()) return j;
  const Surrogate surrogate(plan.axes, outcome.observations);
  const std::vector<double>& best = outcome.evaluations[outcome.best.index].x;
  json nearBest = json::object();
  json along = json::object();
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    along[plan.axes[a].key] =
        surrogateAlong(plan, surrogate, best, a, outcome.best.prediction.mean, nearBest);
  }
  j["best"] = bestJson(plan, outcome, nearBest);
  j["surrogate"] = along;
  return j;
}

}  // namespace granudamp

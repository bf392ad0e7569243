#include "design_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "number_format.hpp"
#include "output_analysis.hpp"
#include "peak_search.hpp"
#include "run_driver.hpp"
#include "validator.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

// The peak study of one design: the template with x on the first numeric variable and the
// others as the one curve's settings.
json evaluationStudy(const DesignPlan& plan, const std::vector<double>& x) {
  json study = plan.studyTemplate;
  study["title"] = plan.title;
  const json settings = designSettings(plan, x);
  if (plan.objective == DesignObjective::BandRms) {
    // A frequency response over the band's frequencies, the design as its one curve.
    study["kind"] = "frequency_response";
    json band = study.value("frequency", json::object());
    if (band.is_object()) band.erase("tolerance");
    band["key"] = "excitation.frequency";
    study["x"] = band;
    study.erase("frequency");
    study["curves"] = json::array({{{"label", "design"}, {"set", settings}}});
    study["peak"] = {{"refine", false}};  // the objective is the band's points, not its peak
    return study;
  }
  study["kind"] = "peak_over_frequency";
  std::size_t xAxis = 0;
  while (plan.axes[xAxis].categorical) ++xAxis;
  const std::string& xKey = plan.axes[xAxis].key;
  study["x"] = {{"key", xKey}, {"values", json::array({settings[xKey]})}};
  json curve = settings;
  curve.erase(xKey);
  study["curves"] = json::array({{{"label", "design"}, {"set", curve}}});
  return study;
}

// A proposal's continuous values to 6 significant digits: 0.084, not 0.08399999999999999, in
// design.json, in messages and in the points' cache keys.
std::vector<double> readable(const DesignPlan& plan, std::vector<double> x) {
  for (std::size_t a = 0; a < x.size(); ++a) {
    if (!plan.axes[a].discrete()) x[a] = std::stod(formatValue(x[a], 6));
  }
  return x;
}

StudyPlan evaluationPlan(const DesignPlan& plan, const std::vector<double>& x) {
  return resolveStudy(evaluationStudy(plan, x), plan.source, plan.directory, plan.studyOverrides);
}

// A design's objective from its study: the peak found, or the band's r.m.s. (with the band's
// largest point as its frequency); none when a point failed.
std::optional<StudyPeak> objectiveOf(const DesignPlan& plan, const StudyOutcome& run) {
  if (!run.failures.empty()) return std::nullopt;
  if (plan.objective == DesignObjective::Peak) {
    if (run.peaks.empty() || !run.peaks.front().found) return std::nullopt;
    return run.peaks.front();
  }
  const std::vector<const StudyPointRecord*> points = sortedPoints(run, 0, SweepDirection::Up);
  if (points.size() < 2) return std::nullopt;
  std::vector<double> frequencies;
  std::vector<Interval> rms;
  StudyPeak band;
  band.found = band.converged = band.bracketed = true;
  const StudyPointRecord* largest = points.front();
  for (const StudyPointRecord* r : points) {
    frequencies.push_back(r->frequency);
    rms.push_back(r->outcome.rms);
    band.converged = band.converged && r->outcome.converged;
    band.multistable = band.multistable || r->outcome.multistable;
    if (r->outcome.rms.value > largest->outcome.rms.value) largest = r;
  }
  band.rms = bandRms(frequencies, rms);
  band.frequency = band.frequencyLow = band.frequencyHigh = largest->frequency;
  band.evaluations = static_cast<int>(points.size());
  return band;
}

// A design already evaluated is not proposed again: its points are deterministic, so a
// second evaluation would repeat the first (from the cache), not sample it anew.
bool isFeasible(const DesignPlan& plan, const DesignOutcome& outcome,
                const std::vector<double>& proposal) {
  const std::vector<double> x = readable(plan, proposal);
  for (const DesignEvaluation& e : outcome.evaluations) {
    if (e.x == x) return false;
  }
  try {
    evaluationPlan(plan, x);
    return true;
  } catch (const CaseError&) {
    return false;  // e.g. the particles do not fit the cavity
  }
}

// The budget is a cap: a design is run only when a design of the mean cost so far fits.
bool budgetFits(const DesignPlan& plan, const DesignOutcome& outcome) {
  const auto done = static_cast<int>(outcome.evaluations.size());
  if (done == 0) return true;
  const bool points = plan.budgetPoints == 0 ||
                      outcome.points + (outcome.points + done - 1) / done <= plan.budgetPoints;
  const bool time = plan.budgetCoreSeconds == 0.0 ||
                    outcome.coreSeconds * (1.0 + 1.0 / done) <= plan.budgetCoreSeconds;
  return points && time;
}

// The peak of the nearest design evaluated is where this one's is expected: its coarse
// pass is a window there (typically 3 of the band's frequencies instead of all).
StudyPlan designStudy(const DesignPlan& plan, const DesignOutcome& outcome,
                      const std::vector<double>& x) {
  StudyPlan study = evaluationPlan(plan, x);
  if (!outcome.evaluations.empty() && plan.objective == DesignObjective::Peak) {
    study.frequency.start =
        outcome.evaluations[nearestObservation(plan.axes, outcome.observations, x)].peak.frequency;
  }
  return study;
}

StudyOutcome runDesignStudy(const StudyPlan& study, const StudyOptions& options,
                            const DesignOutcome& outcome) {
  StudyOptions these = options;
  // The test hook counts the runs of the whole search, not of each design's study.
  if (options.stopAfterRuns > 0) {
    these.stopAfterRuns = std::max(1L, options.stopAfterRuns - outcome.ran);
  }
  StudyOutcome run = runStudy(study, these);
  // A stopped design's peak is not known: the designs so far are in design.json, and the
  // rerun resumes this one's points from their checkpoints.
  if (run.stoppedBy != 0) {
    throw RunStopped("stopped during design " + std::to_string(outcome.evaluations.size() + 1));
  }
  return run;
}

// The design's evaluation, its costs and its observation added to the outcome; false (its
// failures added instead) when it has no objective.
bool addEvaluation(const DesignPlan& plan, const std::vector<double>& x, const StudyOutcome& run,
                   DesignOutcome& outcome) {
  DesignEvaluation e;
  e.x = x;
  e.settings = designSettings(plan, x);
  e.points = static_cast<int>(run.points.size());
  e.ran = run.ran;
  e.reused = run.reused;
  e.records = run.points;
  for (const StudyPointRecord& r : run.points) e.coreSeconds += r.outcome.wallSeconds;
  outcome.points += e.points;
  outcome.coreSeconds += e.coreSeconds;
  outcome.ran += run.ran;
  outcome.reused += run.reused;
  const std::optional<StudyPeak> objective = objectiveOf(plan, run);
  if (!objective) {
    for (const std::string& f : run.failures) outcome.failures.push_back(f);
    if (run.failures.empty()) {
      outcome.failures.push_back("design " + e.settings.dump() + ": no peak");
    }
    return false;
  }
  e.peak = *objective;
  // The interval's standard error, at its own dof; a deterministic point (no particles)
  // gets a floor so that the surrogate stays well posed.
  const double sigma = std::max(standardError(e.peak.rms), 1e-4 * e.peak.rms.value);
  outcome.observations.push_back(Observation{e.x, e.peak.rms.value, sigma});
  outcome.evaluations.push_back(std::move(e));
  outcome.best = bestDesign(plan.axes, outcome.observations);
  return true;
}

}  // namespace

json designSettings(const DesignPlan& plan, const std::vector<double>& x) {
  json settings = plan.fixed;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    const DesignAxis& axis = plan.axes[a];
    if (axis.categorical) {
      settings[axis.key] = plan.labels[a][static_cast<std::size_t>(x[a])];
    } else if (axis.key == "particles.count") {
      settings[axis.key] = std::lround(x[a]);
    } else {
      settings[axis.key] = x[a];
    }
  }
  return settings;
}

DesignPlan loadDesign(const std::string& path, const std::vector<std::string>& overrides) {
  DesignPlan plan = readDesignFile(path, overrides);
  // Every problem of the base, set, frequency and study keys (and of --set's study and case
  // keys), from the first design's study.
  const StudyPlan firstPlan = evaluationPlan(plan, spaceFillingDesign(plan.axes, 0));
  plan.baseCase = firstPlan.baseCase;
  json first = firstPlan.resolved;
  for (const char* k : {"x", "curves", "grid"}) first.erase(k);
  plan.resolved["study"] = first;
  plan.resolved["fixed"] = plan.fixed;
  return plan;
}

DesignOutcome runDesign(const DesignPlan& plan, const StudyOptions& options,
                        const std::function<void(const DesignOutcome&)>& afterEach) {
  const auto started = std::chrono::steady_clock::now();
  DesignOutcome outcome;
  const auto feasible = [&](const std::vector<double>& proposal) {
    return isFeasible(plan, outcome, proposal);
  };
  while (budgetFits(plan, outcome)) {
    const SearchStep step = proposeDesign(plan.axes, outcome.observations, plan.search, feasible);
    if (step.x.empty()) {
      outcome.converged = true;
      break;
    }
    const std::vector<double> x = readable(plan, step.x);
    const StudyPlan study = designStudy(plan, outcome, x);
    if (!addEvaluation(plan, x, runDesignStudy(study, options, outcome), outcome)) break;
    outcome.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    afterEach(outcome);
  }
  return outcome;
}

}  // namespace granudamp

#include "design_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "case_loader.hpp"
#include "number_format.hpp"
#include "output_analysis.hpp"
#include "peak_search.hpp"
#include "run_driver.hpp"
#include "validator.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The case keys a design may vary (issue 17): the cavity, the particles' amount, size, material.
const std::set<std::string> kDesignKeys = {"cavity.length",        "cavity.height",
                                           "cavity.width",         "particles.mass_ratio",
                                           "particles.count",      "particles.radius",
                                           "particles.material"};
const std::set<std::string> kDesignFileKeys = {
    "schema_version", "kind",        "title",     "base",   "set",   "frequency", "fidelity",
    "steady_state",   "continuation", "variables", "constraints", "budget", "search",
    "objective"};
// Passed to the study of each design as they are.
const char* const kStudyKeys[] = {"base", "set", "frequency", "fidelity", "steady_state",
                                  "continuation"};

struct Problems {
  std::string source;
  std::vector<std::string> lines;
  void add(const std::string& where, const std::string& why) {
    lines.push_back(source + ": " + where + ": " + why);
  }
};

bool positiveNumber(const json& v) { return v.is_number() && v.get<double>() > 0.0; }

// One design variable from its entry: {from, to} or {levels: [...]}.
void readAxis(const std::string& key, const json& entry, DesignPlan& plan, Problems& p) {
  const std::string at = "/variables/" + key;
  if (!kDesignKeys.count(key)) {
    std::string keys;
    for (const std::string& k : kDesignKeys) keys += (keys.empty() ? "" : ", ") + k;
    p.add(at, "not a design variable; one of " + keys);
    return;
  }
  if (!entry.is_object()) {
    p.add(at, "must be {from, to} or {levels: [...]}, got " + entry.dump());
    return;
  }
  for (const auto& [k, v] : entry.items()) {
    if (k != "from" && k != "to" && k != "levels") p.add(at + "/" + k, "unknown key");
  }
  DesignAxis axis;
  axis.key = key;
  std::vector<std::string> labels;
  if (entry.contains("levels")) {
    const json& levels = entry["levels"];
    if (!levels.is_array() || levels.empty()) {
      p.add(at + "/levels", "must be a non-empty list, got " + levels.dump());
      return;
    }
    for (std::size_t k = 0; k < levels.size(); ++k) {
      if (key == "particles.material") {
        if (!levels[k].is_string()) {
          p.add(at + "/levels/" + std::to_string(k), "must be a material's name");
          continue;
        }
        labels.push_back(levels[k].get<std::string>());
        axis.levels.push_back(static_cast<double>(k));
      } else if (!positiveNumber(levels[k])) {
        p.add(at + "/levels/" + std::to_string(k), "must be a number > 0, got " + levels[k].dump());
      } else {
        axis.levels.push_back(levels[k].get<double>());
      }
    }
    axis.categorical = key == "particles.material";
  } else if (key == "particles.material") {
    p.add(at, "a material is chosen from {levels: [names]}");
    return;
  } else {
    if (!entry.contains("from") || !entry.contains("to")) {
      p.add(at, "needs from and to (or levels)");
      return;
    }
    if (!positiveNumber(entry["from"]) || !positiveNumber(entry["to"])) {
      p.add(at, "from and to must be numbers > 0");
      return;
    }
    axis.low = entry["from"].get<double>();
    axis.high = entry["to"].get<double>();
    if (!(axis.low < axis.high)) {
      p.add(at, "empty range: from must be below to (fix a variable with --set " + key + "=VALUE)");
      return;
    }
  }
  plan.axes.push_back(axis);
  plan.labels.push_back(labels);
}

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

}  // namespace

bool isDesignDocument(const json& document) {
  return document.is_object() && document.value("kind", json()) == "design";
}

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
  json document = readJsonFile(path);
  DesignPlan plan;
  plan.source = path;
  plan.directory = fs::path(path).parent_path().string();
  Problems p{path, {}};
  if (!isDesignDocument(document)) throw CaseError({path + ": /kind: a design file has kind \"design\""});
  for (const auto& [k, v] : document.items()) {
    if (!kDesignFileKeys.count(k)) p.add("/" + k, "unknown key");
  }
  plan.title = document.value("title", fs::path(path).stem().string());
  if (document.contains("objective")) {
    const json& objective = document["objective"];
    if (objective == "band_rms") {
      plan.objective = DesignObjective::BandRms;
    } else if (objective != "peak") {
      p.add("/objective", "must be \"peak\" (the peak r.m.s. over the band) or \"band_rms\" (the r.m.s. over the band), got " +
                              objective.dump());
    }
  }
  // --set: a design variable is fixed; anything else goes to each design's study.
  std::vector<std::string>& studyOverrides = plan.studyOverrides;
  json variables = document.value("variables", json::object());
  for (const std::string& o : overrides) {
    const auto [key, value] = parseAssignment(o, "--set " + o);
    const std::string head = key.substr(0, key.find('.'));
    if (head == "budget" || head == "search" || head == "constraints") {
      *locateKey(document, key, true) = value;  // the design's own keys
      continue;
    }
    if (variables.is_object() && variables.contains(key)) {
      plan.fixed[key] = value;
      variables.erase(key);
    } else {
      studyOverrides.push_back(o);
    }
  }
  if (!variables.is_object() || (variables.empty() && plan.fixed.empty())) {
    p.add("/variables", "must name at least one design variable: {case key: {from, to}}");
  } else {
    for (const auto& [key, entry] : variables.items()) readAxis(key, entry, plan, p);
    if (variables.empty()) p.add("/variables", "every variable is fixed by --set: nothing to search");
  }
  if (variables.contains("particles.count") && variables.contains("particles.mass_ratio")) {
    p.add("/variables", "particles.count and particles.mass_ratio are alternatives: vary one");
  }
  if (!plan.axes.empty() && std::all_of(plan.axes.begin(), plan.axes.end(),
                  [](const DesignAxis& a) { return a.categorical; })) {
    p.add("/variables", "needs a numeric variable besides the material");
  }
  const json constraints = document.value("constraints", json::object());
  for (const auto& [k, v] : constraints.items()) {
    if (k != "max_mass_ratio") p.add("/constraints/" + k, "unknown key; the constraint is max_mass_ratio");
  }
  if (constraints.contains("max_mass_ratio")) {
    if (!positiveNumber(constraints["max_mass_ratio"])) {
      p.add("/constraints/max_mass_ratio", "must be a number > 0");
    } else {
      const double maxMassRatio = constraints["max_mass_ratio"].get<double>();
      for (DesignAxis& a : plan.axes) {
        if (a.key != "particles.mass_ratio") continue;
        if (a.discrete()) {
          std::erase_if(a.levels, [&](double v) { return v > maxMassRatio; });
          if (a.levels.empty()) p.add("/constraints/max_mass_ratio", "no level of particles.mass_ratio is within it: nobody can meet it");
        } else if (a.low > maxMassRatio) {
          p.add("/constraints/max_mass_ratio", "below the smallest particles.mass_ratio (" + json(a.low).dump() + "): nobody can meet it");
        } else {
          a.high = std::min(a.high, maxMassRatio);
        }
      }
      if (plan.fixed.contains("particles.mass_ratio") &&
          plan.fixed["particles.mass_ratio"].get<double>() > maxMassRatio) {
        p.add("/constraints/max_mass_ratio", "the fixed particles.mass_ratio exceeds it");
      }
    }
  }
  const json budget = document.value("budget", json::object());
  for (const auto& [k, v] : budget.items()) {
    if (k != "points" && k != "core_seconds") {
      p.add("/budget/" + k, "unknown key; the budget is points and/or core_seconds");
    }
  }
  if (!budget.contains("points") && !budget.contains("core_seconds")) {
    p.add("/budget", "needs points (simulated points over the whole search) or core_seconds");
  }
  if (budget.contains("points")) {
    if (!budget["points"].is_number_integer() || budget["points"].get<long>() < 1) {
      p.add("/budget/points", "must be an integer >= 1 (simulated points over the whole search), got " +
                                  budget["points"].dump());
    } else {
      plan.budgetPoints = budget["points"].get<int>();
    }
  }
  if (budget.contains("core_seconds")) {
    if (!positiveNumber(budget["core_seconds"])) {
      p.add("/budget/core_seconds", "must be a number > 0 (the runs' wall times summed), got " +
                                        budget["core_seconds"].dump());
    } else {
      plan.budgetCoreSeconds = budget["core_seconds"].get<double>();
    }
  }
  const json search = document.value("search", json::object());
  for (const auto& [k, v] : search.items()) {
    if (k != "initial_designs" && k != "stop_fraction") p.add("/search/" + k, "unknown key");
  }
  if (search.contains("initial_designs")) {
    if (!search["initial_designs"].is_number_integer() || search["initial_designs"].get<int>() < 2) {
      p.add("/search/initial_designs", "must be an integer >= 2");
    } else {
      plan.search.initialDesigns = search["initial_designs"].get<int>();
    }
  }
  if (search.contains("stop_fraction")) {
    if (!positiveNumber(search["stop_fraction"])) {
      p.add("/search/stop_fraction", "must be a number > 0");
    } else {
      plan.search.stopFraction = search["stop_fraction"].get<double>();
    }
  }
  plan.search.budget = 1 << 20;  // the points budget stops the search
  if (!p.lines.empty()) throw CaseError(p.lines);
  for (const char* k : kStudyKeys) {
    if (document.contains(k)) plan.studyTemplate[k] = document[k];
  }
  // Every problem of the base, set, frequency and study keys (and of --set's study and case
  // keys), from the first design's study.
  const StudyPlan firstPlan = evaluationPlan(plan, spaceFillingDesign(plan.axes, 0));
  plan.baseCase = firstPlan.baseCase;
  json first = firstPlan.resolved;
  for (const char* k : {"x", "curves", "grid"}) first.erase(k);
  plan.resolved = document;
  plan.resolved["study"] = first;
  plan.resolved["fixed"] = plan.fixed;
  return plan;
}

DesignOutcome runDesign(const DesignPlan& plan, const StudyOptions& options,
                        const std::function<void(const DesignOutcome&)>& afterEach) {
  const auto started = std::chrono::steady_clock::now();
  DesignOutcome outcome;
  // A design already evaluated is not proposed again: its points are deterministic, so a
  // second evaluation would repeat the first (from the cache), not sample it anew.
  const auto feasible = [&](const std::vector<double>& proposal) {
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
  };
  // The budget is a cap: a design is run only when a design of the mean cost so far fits.
  const auto fits = [&] {
    const auto done = static_cast<int>(outcome.evaluations.size());
    if (done == 0) return true;
    const bool points = plan.budgetPoints == 0 ||
                        outcome.points + (outcome.points + done - 1) / done <= plan.budgetPoints;
    const bool time = plan.budgetCoreSeconds == 0.0 ||
                      outcome.coreSeconds * (1.0 + 1.0 / done) <= plan.budgetCoreSeconds;
    return points && time;
  };
  while (fits()) {
    const SearchStep step = proposeDesign(plan.axes, outcome.observations, plan.search, feasible);
    if (step.x.empty()) {
      outcome.converged = true;
      break;
    }
    const std::vector<double> x = readable(plan, step.x);
    StudyPlan study = evaluationPlan(plan, x);
    // The peak of the nearest design evaluated is where this one's is expected: its coarse
    // pass is a window there (typically 3 of the band's frequencies instead of all).
    if (!outcome.evaluations.empty() && plan.objective == DesignObjective::Peak) {
      study.frequency.start =
          outcome.evaluations[nearestObservation(plan.axes, outcome.observations, x)].peak.frequency;
    }
    StudyOptions these = options;
    // The test hook counts the runs of the whole search, not of each design's study.
    if (options.stopAfterRuns > 0) these.stopAfterRuns = std::max(1L, options.stopAfterRuns - outcome.ran);
    const StudyOutcome run = runStudy(study, these);
    // A stopped design's peak is not known: the designs so far are in design.json, and the
    // rerun resumes this one's points from their checkpoints.
    if (run.stoppedBy != 0) {
      throw RunStopped("stopped during design " + std::to_string(outcome.evaluations.size() + 1));
    }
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
      if (run.failures.empty()) outcome.failures.push_back("design " + e.settings.dump() + ": no peak");
      break;
    }
    e.peak = *objective;
    // The interval's standard error, at its own dof; a deterministic point (no particles)
    // gets a floor so that the surrogate stays well posed.
    const double sigma = std::max(standardError(e.peak.rms), 1e-4 * e.peak.rms.value);
    outcome.observations.push_back(Observation{e.x, e.peak.rms.value, sigma});
    outcome.evaluations.push_back(std::move(e));
    outcome.best = bestDesign(plan.axes, outcome.observations);
    outcome.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    afterEach(outcome);
  }
  return outcome;
}

}  // namespace granudamp

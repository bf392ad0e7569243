#include "study_report.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

#include "case_loader.hpp"
#include "code_version.hpp"
#include "run_warnings.hpp"
#include "study_runner.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

// The keys a point varies, in a fixed order: the curves' settings, x, the frequency.
std::vector<std::string> sweptKeys(const StudyPlan& plan) {
  std::vector<std::string> keys;
  const auto add = [&keys](const std::string& k) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  for (const StudyCurve& c : plan.curves) {
    for (const auto& [key, value] : c.settings.items()) add(key);
  }
  add(plan.xKey);
  add("excitation.frequency");
  return keys;
}

json pointJson(const StudyPlan& plan, const StudyPointRecord& r) {
  json p = {{"curve", plan.curves[r.curve].label},
            {"direction", directionName(r.direction)},
            {"role", r.role}};
  for (const auto& [key, value] : plan.curves[r.curve].settings.items()) p[key] = value;
  p[plan.xKey] = r.x;
  p["excitation.frequency"] = r.frequency;
  json outcome = r.outcome;
  for (const char* omitted : kReportOmits) outcome.erase(omitted);
  for (const auto& [key, value] : outcome.items()) p[key] = value;
  // A characterization's level as the study gave it (the point's own is a w^2 / g again).
  if (const double level = plan.curves[r.curve].acceleration; level > 0.0 && p.contains("acceleration")) {
    p["acceleration"] = level;
  }
  if (!r.outcome.failed()) {
    const LoadedCase loaded =
        resolveCase(pointCase(plan, plan.curves[r.curve], r.x, r.frequency), plan.source);
    const PointOutcome& o = r.outcome;
    RunFacts facts;
    facts.maxOverlapRatio = o.maxOverlapRatio;
    facts.energyBalanceError = o.energyBalanceError;
    facts.particlesOutside = o.particlesOutside;
    if (plan.energyBalanceLimit) facts.energyBalanceLimit = *plan.energyBalanceLimit;
    if (plan.leastStepsPerContact) facts.leastStepsPerContact = *plan.leastStepsPerContact;
    facts.reachedPrecision = o.converged;
    facts.relativeHalfWidth = o.rms.relativeHalfWidth();
    facts.precision = plan.steadyState.precision;
    p["warnings"] = warningsJson(runWarnings(loaded, facts));
  }
  return p;
}

// report.json's curves: each with the x key and the PNGs that draw it.
json curvesJson(const StudyPlan& plan, const std::vector<CurveSeries>& series,
                const StudyPlots& plots) {
  json curves = json::array();
  for (const CurveSeries& s : series) {
    json curve = curveJson(s);
    curve["x_key"] = plan.xKey;
    curve["png"] = plots.curves;
    if (s.peaks) curve["peak_frequency_png"] = plots.peakFrequency;
    if (!plots.decay.empty()) curve["decay_png"] = plots.decay;
    if (!plots.effectiveDamping.empty()) curve["effective_damping_png"] = plots.effectiveDamping;
    curves.push_back(std::move(curve));
  }
  return curves;
}

std::string csvField(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    std::string text = v.get<std::string>();
    std::string quoted = "\"";
    for (const char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return quoted + "\"";
  }
  return v.dump();
}

}  // namespace

json machineJson() {
  const std::string host = hostName();
  std::string model;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return {{"host", host},
          {"cores", std::thread::hardware_concurrency()},
          {"processor", model}};
}

namespace {

// The load balance: each rank's time in jobs over its threads' time in the study.
json ranksJson(const StudyOutcome& outcome) {
  json ranks = json::array();
  for (const RankLoad& r : outcome.ranks) {
    ranks.push_back({{"rank", r.rank},
                     {"host", r.host},
                     {"threads", r.threads},
                     {"jobs", r.jobs},
                     {"points", r.points},
                     {"busy_seconds", r.busySeconds},
                     {"busy_fraction", outcome.wallSeconds > 0.0
                                           ? r.busySeconds / (r.threads * outcome.wallSeconds)
                                           : 0.0}});
  }
  return ranks;
}

// What the study did: its points' precision and states, its peaks, its failures, its time.
json summaryJson(const StudyPlan& plan, const StudyOutcome& outcome) {
  int converged = 0, multistable = 0;
  std::vector<double> relative;  // of the measured points' intervals
  for (const StudyPointRecord& r : outcome.points) {
    if (r.outcome.converged) ++converged;
    if (r.outcome.multistable) ++multistable;
    if (!r.outcome.failed()) relative.push_back(r.outcome.rms.relativeHalfWidth());
  }
  std::sort(relative.begin(), relative.end());
  const json median = relative.empty() ? json(nullptr) : json(relative[relative.size() / 2]);
  const json worst = relative.empty() ? json(nullptr) : json(relative.back());
  return {{"complete", outcome.stoppedBy == 0},
          {"stopped_by_signal", outcome.stoppedBy},
          {"points", outcome.points.size()},
          {"converged", converged},
          {"multistable", multistable},
          {"precision", plan.steadyState.precision},
          {"confidence", plan.steadyState.confidence},
          {"median_rms_ci_rel", median},
          {"worst_rms_ci_rel", worst},
          {"peaks", outcome.peaks.size()},
          {"peaks_widened", widenedPeaks(outcome)},
          {"failed", outcome.failures.size()},
          {"ran", outcome.ran},
          {"reused", outcome.reused},
          {"wall_seconds", outcome.wallSeconds},
          {"time",
           {{"settle_seconds", outcome.time.settle},
            {"warmup_seconds", outcome.time.warmup},
            {"measured_seconds", outcome.time.measured},
            {"other_seconds", outcome.time.other()},
            {"core_seconds", outcome.time.cores}}},
          {"ranks", ranksJson(outcome)}};
}

}  // namespace

json studyReportJson(const StudyPlan& plan, const StudyOutcome& outcome,
                     const std::vector<CurveSeries>& series, const StudyPlots& plots) {
  json points = json::array();
  for (const StudyPointRecord& r : outcome.points) points.push_back(pointJson(plan, r));
  return {
      {"granudamp_version", GRANUDAMP_CODE_VERSION},
      {"study_file", plan.source},
      {"title", plan.title},
      {"kind", studyKindName(plan.kind)},
      {"fidelity", plan.fidelity},
      {"study", plan.resolved},
      {"machine", machineJson()},
      {"summary", summaryJson(plan, outcome)},
      {"points", points},
      {"curves", curvesJson(plan, series, plots)},
  };
}

std::string studyPointsCsv(const StudyPlan& plan, const StudyOutcome& outcome) {
  const std::vector<std::string> swept = sweptKeys(plan);
  static const char* const measured[] = {
      "rms_displacement",  "rms_ci_low",     "rms_ci_high",  "rms_ci_rel",
      "warmup_time",       "blocks_used",    "starts",       "multistable",
      "max_displacement",  "converged",      "excited_time", "wall_seconds",
      "particle_count",    "power_input",    "energy_balance_error",
      "max_overlap_ratio", "key",            "continued_from", "error"};
  // A characterization's map: each point's damper.
  static const char* const damper[] = {
      "amplitude",         "acceleration",         "effective_mass",
      "effective_mass_ci_low", "effective_mass_ci_high", "effective_mass_ratio",
      "effective_damping", "effective_damping_ci_low", "effective_damping_ci_high",
      "loss_factor",       "power_input_ci_low",   "power_input_ci_high",
      "dissipated_power",  "harmonic_share",       "harmonic_share_ci_low",
      "harmonic_share_ci_high", "force_amplitude"};
  std::vector<const char*> columns(std::begin(measured), std::end(measured));
  if (plan.kind == StudyKind::Characterization) {
    columns.insert(columns.end(), std::begin(damper), std::end(damper));
  }
  std::ostringstream out;
  out << "curve,direction,role";
  for (const std::string& k : swept) out << "," << k;
  for (const char* k : columns) out << "," << k;
  out << "\n";
  for (const StudyPointRecord& r : outcome.points) {
    const json p = pointJson(plan, r);
    out << csvField(p["curve"]) << "," << p["direction"].get<std::string>() << ","
        << p["role"].get<std::string>();
    for (const std::string& k : swept) out << "," << csvField(p.value(k, json(nullptr)));
    for (const char* k : columns) out << "," << csvField(p.value(k, json(nullptr)));
    out << "\n";
  }
  return out.str();
}

}  // namespace granudamp

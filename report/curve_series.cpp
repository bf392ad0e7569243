#include "curve_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granudamp {

using nlohmann::json;

namespace {

CurvePoint responsePoint(const StudyPointRecord& r) {
  CurvePoint p;
  p.x = r.x;
  p.measured = !r.outcome.failed();
  p.rms = r.outcome.rms;
  p.converged = r.outcome.converged;
  p.multistable = r.outcome.multistable;
  return p;
}

CurvePoint peakPoint(const StudyPeak& peak) {
  CurvePoint p;
  p.x = peak.x;
  p.measured = peak.found;
  p.rms = peak.rms;
  p.converged = peak.found && peak.converged;
  p.multistable = peak.found && peak.multistable;
  p.frequency = peak.frequency;
  p.frequencyLow = peak.frequencyLow;
  p.frequencyHigh = peak.frequencyHigh;
  p.bracketed = peak.found && peak.bracketed;
  p.widened = peak.found && peak.widened;
  p.candidates = peak.candidates;
  p.runnerUp = peak.runnerUp;
  return p;
}

// report.json's "peak" of a frequency response's curve.
json refinedPeakJson(const CurvePoint& p) {
  return {{"frequency", p.frequency},         {"frequency_low", p.frequencyLow},
          {"frequency_high", p.frequencyHigh}, {"rms_displacement", p.rms.value},
          {"rms_ci_low", p.rms.low},           {"rms_ci_high", p.rms.high},
          {"converged", p.converged},          {"multistable", p.multistable},
          {"bracketed", p.bracketed},          {"candidates", p.candidates},
          {"widened", p.widened},              {"runner_up_precision", p.runnerUp}};
}

CurvePoint refinedPeakOfJson(const json& j, double confidence) {
  CurvePoint p;
  p.measured = true;
  p.frequency = p.x = j.at("frequency");
  p.frequencyLow = j.at("frequency_low");
  p.frequencyHigh = j.at("frequency_high");
  p.rms = Interval{j.at("rms_displacement"), j.at("rms_ci_low"), j.at("rms_ci_high"), confidence,
                   INFINITY};
  p.converged = j.value("converged", false);
  p.multistable = j.value("multistable", false);
  p.bracketed = j.value("bracketed", false);
  p.candidates = j.value("candidates", 0);
  p.widened = j.value("widened", false);
  p.runnerUp = j.value("runner_up_precision", 1.0);
  return p;
}

// A case document's values by dotted path ({"particles": {"material": "x"}} ->
// {"particles.material": "x"}), arrays as values.
void addDottedLeaves(const json& document, const std::string& prefix, json& out) {
  for (const auto& [key, value] : document.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      addDottedLeaves(value, path, out);
    } else {
      out[path] = value;
    }
  }
}

// A curve's case values as the findings read them: the base case's, under the curve's own.
json curveSettings(const json& baseCase, const json& own) {
  json settings = json::object();
  if (baseCase.is_object()) addDottedLeaves(baseCase, "", settings);
  for (const auto& [key, value] : own.items()) settings[key] = value;
  return settings;
}

// A measured value, or null where the point failed.
json orNull(const CurvePoint& p, double value) { return p.measured ? json(value) : json(nullptr); }

double numberOrNaN(const json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::vector<CurveSeries> curveSeries(const StudyPlan& plan, const StudyOutcome& outcome) {
  std::vector<CurveSeries> all;
  const bool peaks = plan.kind == StudyKind::PeakOverFrequency;
  for (int c = 0; c < static_cast<int>(plan.curves.size()); ++c) {
    for (const SweepDirection d : plan.directions) {
      CurveSeries s{curveLabel(plan, c, d), plan.curves[c].label, d, peaks, false,
                    curveSettings(plan.baseCase, plan.curves[c].settings), {}, std::nullopt};
      // Bare: the curve's first point (the report's order) ran without particles.
      const auto first = std::find_if(outcome.points.begin(), outcome.points.end(),
                                      [&](const StudyPointRecord& r) {
                                        return r.curve == c && r.direction == d;
                                      });
      s.bare = first != outcome.points.end() && !first->outcome.failed() &&
               first->outcome.particleCount == 0;
      if (peaks) {
        for (const StudyPeak& p : sortedPeaks(outcome, c, d)) s.points.push_back(peakPoint(p));
      } else {
        for (const StudyPointRecord* r : sortedPoints(outcome, c, d)) {
          s.points.push_back(responsePoint(*r));
        }
        const std::vector<StudyPeak> found = sortedPeaks(outcome, c, d);
        if (!found.empty() && found.front().found) s.refinedPeak = peakPoint(found.front());
      }
      all.push_back(std::move(s));
    }
  }
  return all;
}

json curveJson(const CurveSeries& s) {
  json x = json::array(), y = json::array(), low = json::array(), high = json::array();
  json converged = json::array(), multistable = json::array();
  json frequency = json::array(), frequencyLow = json::array(), frequencyHigh = json::array();
  json bracketed = json::array(), candidates = json::array(), widened = json::array();
  for (const CurvePoint& p : s.points) {
    x.push_back(p.x);
    y.push_back(orNull(p, p.rms.value));
    low.push_back(orNull(p, p.rms.low));
    high.push_back(orNull(p, p.rms.high));
    converged.push_back(p.converged);
    multistable.push_back(p.multistable);
    frequency.push_back(orNull(p, p.frequency));
    frequencyLow.push_back(orNull(p, p.frequencyLow));
    frequencyHigh.push_back(orNull(p, p.frequencyHigh));
    bracketed.push_back(p.bracketed);
    candidates.push_back(p.measured ? json(p.candidates) : json(nullptr));
    widened.push_back(p.widened);
  }
  json curve = {{"label", s.label},     {"curve", s.curve},         {"direction", directionName(s.direction)},
                {"y_key", "rms_displacement"}, {"x", x},           {"y", y},
                {"y_ci_low", low},      {"y_ci_high", high},        {"converged", converged},
                {"multistable", multistable}};
  if (s.peaks) {
    curve["peak_frequency"] = frequency;
    curve["peak_frequency_low"] = frequencyLow;
    curve["peak_frequency_high"] = frequencyHigh;
    curve["peak_bracketed"] = bracketed;
    curve["peak_candidates"] = candidates;
    curve["peak_widened"] = widened;
  }
  if (s.refinedPeak) curve["peak"] = refinedPeakJson(*s.refinedPeak);
  return curve;
}

std::vector<CurveSeries> curveSeriesOfReport(const json& report) {
  const double confidence = report.value("/summary/confidence"_json_pointer, kConfidence);
  std::vector<CurveSeries> all;
  for (const json& c : report.at("curves")) {
    CurveSeries s;
    s.label = c.at("label");
    s.curve = c.at("curve");
    s.direction = c.value("direction", "up") == "down" ? SweepDirection::Down : SweepDirection::Up;
    s.peaks = c.contains("peak_frequency");
    // Optional columns (a report of an older version, a hand-made one): an absent interval
    // is the value's own, an absent flag false.
    const auto column = [&c](const char* key, std::size_t i, const json& otherwise) {
      return c.contains(key) ? c[key][i] : otherwise;
    };
    for (std::size_t i = 0; i < c.at("x").size(); ++i) {
      CurvePoint p;
      p.x = c["x"][i];
      const json& y = c.at("y")[i];
      p.measured = y.is_number();
      // The report holds no dof: read back, intervals are compared, never combined.
      p.rms = Interval{numberOrNaN(y), numberOrNaN(column("y_ci_low", i, y)),
                       numberOrNaN(column("y_ci_high", i, y)), confidence, INFINITY};
      p.converged = column("converged", i, false).get<bool>();
      p.multistable = column("multistable", i, false).get<bool>();
      if (s.peaks) {
        p.frequency = numberOrNaN(c["peak_frequency"][i]);
        p.frequencyLow = numberOrNaN(column("peak_frequency_low", i, nullptr));
        p.frequencyHigh = numberOrNaN(column("peak_frequency_high", i, nullptr));
        p.bracketed = column("peak_bracketed", i, false).get<bool>();
        p.widened = column("peak_widened", i, false).get<bool>();
        const json candidates = column("peak_candidates", i, nullptr);
        p.candidates = candidates.is_number() ? candidates.get<int>() : 0;
      }
      s.points.push_back(p);
    }
    if (c.contains("peak")) s.refinedPeak = refinedPeakOfJson(c["peak"], confidence);
    for (const json& point : report.at("points")) {
      if (point.at("curve") != c.at("curve") || point.at("direction") != c.at("direction")) continue;
      s.settings = curveSettings(report.value("/study/base_case"_json_pointer, json::object()), point);
      s.bare = point.value("particle_count", -1) == 0;
      break;
    }
    all.push_back(std::move(s));
  }
  return all;
}

}  // namespace granudamp

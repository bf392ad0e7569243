#include "prediction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <map>

#include "number_format.hpp"
#include "structure_response.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

CaseError mapError(const std::string& source, const std::string& reason) {
  return CaseError({source + ": " + reason});
}

Interval intervalOf(const json& point, const std::string& name) {
  const double value = point.at(name).get<double>();
  const json& low = point.at(name + "_ci_low");
  const json& high = point.at(name + "_ci_high");
  return {value, low.is_number() ? low.get<double>() : value,
          high.is_number() ? high.get<double>() : value, kConfidence,
          low.is_number() ? INFINITY : 0.0};
}

double endOf(const Interval& x, IntervalEnd end) {
  return end == IntervalEnd::Low ? x.low : end == IntervalEnd::High ? x.high : x.value;
}

// A row's value at Gamma, linear in log Gamma; none outside its levels.
std::optional<DamperValue> rowAt(const std::vector<DamperMapPoint>& row, double gamma,
                                 IntervalEnd massEnd, IntervalEnd dampingEnd) {
  if (gamma < row.front().acceleration || gamma > row.back().acceleration) return std::nullopt;
  std::size_t i = 1;
  while (i + 1 < row.size() && row[i].acceleration < gamma) ++i;
  const DamperMapPoint& a = row[i - 1];
  const DamperMapPoint& b = row[i];
  const double t = std::log(gamma / a.acceleration) / std::log(b.acceleration / a.acceleration);
  const auto blend = [t](double u, double v) { return u + t * (v - u); };
  return DamperValue{blend(endOf(a.mass, massEnd), endOf(b.mass, massEnd)),
                     blend(endOf(a.damping, dampingEnd), endOf(b.damping, dampingEnd))};
}

// The two rows around f and f's weight on the second; none outside the frequencies.
std::optional<std::pair<std::size_t, double>> bracket(const DamperMap& map, double f) {
  const std::vector<double>& fs = map.frequencies;
  constexpr double kSlack = 1e-9;  // a structure's grid value equal to the map's, to rounding
  if (f < fs.front() - kSlack || f > fs.back() + kSlack) return std::nullopt;
  if (fs.size() == 1) return std::pair<std::size_t, double>{0, 0.0};
  std::size_t i = 1;
  while (i + 1 < fs.size() && fs[i] < f) ++i;
  const double t = std::clamp((f - fs[i - 1]) / (fs[i] - fs[i - 1]), 0.0, 1.0);
  return std::pair<std::size_t, double>{i - 1, t};
}

}  // namespace

DamperMap readDamperMap(const std::string& dir) {
  DamperMap map;
  map.source = (std::filesystem::path(dir) / "report.json").string();
  json report;
  try {
    report = readJsonFile(map.source);
  } catch (const CaseError&) {
    throw mapError(map.source, "cannot be read: give the --out folder of a characterization study");
  }
  if (report.value("kind", "") != "characterization") {
    throw mapError(map.source, "is not a characterization's report (kind '" +
                                   report.value("kind", "") + "')");
  }
  map.damper = resolveCase(report.at("study").at("base_case"), map.source);
  map.gravity = map.damper.scene.gravity.norm();
  // Rows by increasing frequency (the map's order), each by increasing Gamma.
  std::map<double, std::vector<DamperMapPoint>> rows;
  for (const json& p : report.at("points")) {
    if (!p.contains("effective_mass") || p.contains("error")) continue;
    rows[p.at("frequency").get<double>()].push_back(
        DamperMapPoint{p.at("acceleration").get<double>(), intervalOf(p, "effective_mass"),
                       intervalOf(p, "effective_damping")});
  }
  if (rows.empty()) throw mapError(map.source, "holds no measured point");
  for (auto& [frequency, row] : rows) {
    std::sort(row.begin(), row.end(), [](const DamperMapPoint& a, const DamperMapPoint& b) {
      return a.acceleration < b.acceleration;
    });
    if (row.size() < 2) {
      throw mapError(map.source, "f = " + formatValue(frequency) +
                                     " Hz has fewer than two measured levels: no map to read");
    }
    map.frequencies.push_back(frequency);
    map.rows.push_back(std::move(row));
  }
  return map;
}

std::pair<double, double> accelerationRange(const DamperMap& map, double frequency) {
  const auto b = bracket(map, frequency);
  if (!b) return {NAN, NAN};
  const auto& r0 = map.rows[b->first];
  const auto& r1 = map.rows[std::min(b->first + 1, map.rows.size() - 1)];
  return {std::max(r0.front().acceleration, r1.front().acceleration),
          std::min(r0.back().acceleration, r1.back().acceleration)};
}

std::optional<DamperValue> damperAt(const DamperMap& map, double frequency, double acceleration,
                                    IntervalEnd massEnd, IntervalEnd dampingEnd) {
  const auto b = bracket(map, frequency);
  if (!b) return std::nullopt;
  const auto [i, t] = *b;
  const auto lower = rowAt(map.rows[i], acceleration, massEnd, dampingEnd);
  if (!lower || t == 0.0) return lower;
  const auto upper = rowAt(map.rows[i + 1], acceleration, massEnd, dampingEnd);
  if (!upper) return std::nullopt;
  return DamperValue{lower->mass + t * (upper->mass - lower->mass),
                     lower->damping + t * (upper->damping - lower->damping)};
}

namespace {

// Every cavity amplitude A in the map's range with A |1 - G Z(A)| = |X0|, by a scan in log A
// and bisection; `below`/`above`: the balance's sign at the range's ends says the solution lies
// outside it.
struct Roots {
  std::vector<double> amplitudes;
  bool below = false, above = false;
};
Roots balanceRoots(const DamperMap& map, const PrimarySystem& structure,
                   const Excitation& excitation, IntervalEnd massEnd, IntervalEnd dampingEnd) {
  const double f = excitation.frequency, w = 2.0 * M_PI * f;
  const std::complex<double> g = cavityReceptance(structure, f);
  const double bare = std::abs(bareCavityResponse(structure, excitation));
  // Plain names: a lambda may not capture structured bindings before C++20.
  const std::pair<double, double> range = accelerationRange(map, f);
  const double gammaLow = range.first, gammaHigh = range.second;
  const double toAmplitude = map.gravity / (w * w);
  const auto balance = [&](double amplitude) {
    const DamperValue d =
        *damperAt(map, f, std::clamp(amplitude / toAmplitude, gammaLow, gammaHigh), massEnd,
                  dampingEnd);
    const std::complex<double> z(d.mass * w * w, -w * d.damping);
    return amplitude * std::abs(1.0 - g * z) - bare;
  };
  constexpr int kScan = 400;
  const double a0 = gammaLow * toAmplitude, a1 = gammaHigh * toAmplitude;
  Roots roots;
  double previousA = a0, previous = balance(a0);
  roots.below = previous > 0.0;
  for (int k = 1; k <= kScan; ++k) {
    const double a = a0 * std::pow(a1 / a0, static_cast<double>(k) / kScan);
    const double value = balance(a);
    if ((previous <= 0.0) != (value <= 0.0)) {
      double lo = previousA, hi = a;
      for (int it = 0; it < 80; ++it) {
        const double mid = std::sqrt(lo * hi);
        ((balance(mid) <= 0.0) == (previous <= 0.0) ? lo : hi) = mid;
      }
      roots.amplitudes.push_back(std::sqrt(lo * hi));
    }
    previousA = a;
    previous = value;
  }
  roots.above = previous < 0.0;
  return roots;
}

}  // namespace

PredictedResponse predictResponse(const DamperMap& map, const PrimarySystem& structure,
                                  const Excitation& excitation) {
  PredictedResponse out;
  const double f = excitation.frequency;
  if (!bracket(map, f)) {
    out.outside = true;
    out.outsideReason = "f = " + formatValue(f) + " Hz is outside the map's " +
                        formatValue(map.frequencies.front()) + " to " +
                        formatValue(map.frequencies.back()) + " Hz";
    return out;
  }
  const Roots roots = balanceRoots(map, structure, excitation, IntervalEnd::Value, IntervalEnd::Value);
  const auto [gammaLow, gammaHigh] = accelerationRange(map, f);
  out.amplitudes = roots.amplitudes;
  if (out.amplitudes.empty()) {
    out.outside = true;
    out.outsideReason = "f = " + formatValue(f) + " Hz: the cavity's response lies " +
                        (roots.below ? "below the map's smallest Gamma " + formatValue(gammaLow)
                                     : "above the map's largest Gamma " + formatValue(gammaHigh)) +
                        " (characterize the damper " +
                        (roots.below ? "at smaller" : "at larger") + " accelerations)";
    return out;
  }
  const double w = 2.0 * M_PI * f, toAmplitude = map.gravity / (w * w);
  out.low = out.high = out.amplitudes.back();
  for (const IntervalEnd m : {IntervalEnd::Low, IntervalEnd::High}) {
    for (const IntervalEnd c : {IntervalEnd::Low, IntervalEnd::High}) {
      const Roots corner = balanceRoots(map, structure, excitation, m, c);
      // A corner whose root left the map bounds the band by the map's edge.
      const double largest = !corner.amplitudes.empty() ? corner.amplitudes.back()
                             : corner.below              ? gammaLow * toAmplitude
                                                         : gammaHigh * toAmplitude;
      out.low = std::min(out.low, largest);
      out.high = std::max(out.high, largest);
    }
  }
  return out;
}

std::string damperMismatch(const DamperMap& map, const LoadedCase& point) {
  const json& mine = map.damper.resolved;
  const json& theirs = point.resolved;
  for (const char* section : {"cavity", "contact", "gravity"}) {
    if (mine.value(section, json()) != theirs.value(section, json())) {
      return std::string(section) + " differs from the map's";
    }
  }
  for (const char* key : {"radius", "material"}) {
    if (mine.at("particles").value(key, json()) != theirs.at("particles").value(key, json())) {
      return std::string("particles.") + key + " " + theirs.at("particles").value(key, json()).dump() +
             " against the map's " + mine.at("particles").value(key, json()).dump();
    }
  }
  if (map.damper.derived.particleCount != point.derived.particleCount) {
    return std::to_string(point.derived.particleCount) + " particles against the map's " +
           std::to_string(map.damper.derived.particleCount);
  }
  if (map.damper.scene.excitation.direction != point.scene.excitation.direction) {
    return "excitation.direction differs from the map's";
  }
  return "";
}

StructurePrediction predictStudy(const DamperMap& map, const StudyPlan& plan) {
  if (plan.kind != StudyKind::FrequencyResponse) {
    throw CaseError({plan.source + ": a prediction is of a frequency_response study, not a " +
                     studyKindName(plan.kind)});
  }
  const auto begin = std::chrono::steady_clock::now();
  StructurePrediction out;
  std::vector<std::string> outside;
  bool damped = false;
  for (int c = 0; c < static_cast<int>(plan.curves.size()); ++c) {
    const StudyCurve& curve = plan.curves[static_cast<std::size_t>(c)];
    std::vector<PredictedPoint> points;
    std::string skipped;
    for (const double x : plan.xValues) {
      const double f = pointFrequency(plan, x);
      const LoadedCase point = resolveCase(pointCase(plan, curve, x, f), plan.source);
      const Excitation& e = point.scene.excitation;
      if (e.signal != SignalKind::Harmonic ||
          (e.mode != ExcitationMode::Base && e.mode != ExcitationMode::Force)) {
        throw CaseError({plan.source + ": curve '" + curve.label +
                         "': a prediction needs a harmonic base or force drive"});
      }
      PredictedPoint p;
      p.curve = c;
      p.frequency = f;
      p.bare = point.derived.particleCount == 0;
      if (p.bare) {
        p.rms = p.rmsLow = p.rmsHigh = std::abs(bareCavityResponse(point.scene.primary, e)) / M_SQRT2;
      } else if (const std::string why = damperMismatch(map, point); !why.empty()) {
        skipped = curve.label + ": " + why;
        break;
      } else {
        damped = true;
        p.response = predictResponse(map, point.scene.primary, e);
        if (p.response.outside) {
          outside.push_back("curve '" + curve.label + "', " + p.response.outsideReason);
          continue;
        }
        const double w = 2.0 * M_PI * f, amplitude = p.response.amplitudes.back();
        p.rms = amplitude / M_SQRT2;
        p.rmsLow = p.response.low / M_SQRT2;
        p.rmsHigh = p.response.high / M_SQRT2;
        p.acceleration = amplitude * w * w / map.gravity;
        p.damper = damperAt(map, f, p.acceleration);
      }
      points.push_back(p);
    }
    if (!skipped.empty()) {
      out.skippedCurves.push_back(skipped);
      continue;
    }
    out.points.insert(out.points.end(), points.begin(), points.end());
  }
  if (!outside.empty()) {
    std::vector<std::string> problems{plan.source + ": the prediction would extrapolate the map " +
                                      map.source + " at " + std::to_string(outside.size()) +
                                      " points:"};
    problems.insert(problems.end(), outside.begin(), outside.end());
    throw CaseError(problems);
  }
  if (!damped) {
    std::vector<std::string> problems{plan.source + ": no curve has the map's damper (" +
                                      map.source + ")"};
    problems.insert(problems.end(), out.skippedCurves.begin(), out.skippedCurves.end());
    throw CaseError(problems);
  }
  out.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return out;
}

}  // namespace granudamp

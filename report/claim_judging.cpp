#include "claim_judging.hpp"

#include <algorithm>
#include <cmath>

#include "number_format.hpp"
#include "statistics.hpp"

namespace granudamp {

std::string mm(double metres) { return formatFixed(1e3 * metres, 2) + " mm"; }

std::string percent(double fraction, int digits) {
  return formatFixed(100.0 * fraction, digits) + "%";
}

std::string mmWithInterval(const Interval& e) {
  return formatFixed(1e3 * e.value, 2) + " mm [" + formatFixed(1e3 * e.low, 2) + ", " +
         formatFixed(1e3 * e.high, 2) + "]";
}

std::string spreadText(const Interval& e) {
  return percent(e.value) + " [" + percent(e.low) + ", " + percent(e.high) + "]";
}

std::string list(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

Tri below(const Interval& a, const Interval& b) {
  if (!a.exists() || !b.exists()) return Tri::Undecided;
  if (a.high < b.low) return Tri::Yes;
  if (a.low > b.high) return Tri::No;
  return Tri::Undecided;
}

double separatingPrecision(double a, double b) {
  return a + b > 0.0 ? std::abs(a - b) / (a + b) : 0.0;
}

void Tally::add(Tri t, double precision) {
  anyNo = anyNo || t == Tri::No;
  if (t == Tri::Undecided) {
    anyUndecided = true;
    needed = std::min(needed, precision);
  }
}

void Tally::add(const Tally& other) {
  anyNo = anyNo || other.anyNo;
  anyUndecided = anyUndecided || other.anyUndecided;
  if (other.anyUndecided) needed = std::min(needed, other.needed);
}

std::vector<double> values(const CurveSeries& c) {
  std::vector<double> v;
  for (const CurvePoint& p : c.points) v.push_back(p.rms.value);
  return v;
}

Interval peakOf(const CurveSeries& c) {
  if (c.refinedPeak) return c.refinedPeak->rms;
  std::vector<Interval> rms;
  for (const CurvePoint& p : c.points) rms.push_back(p.rms);
  return maximumHull(rms);
}

Location peakLocation(const CurveSeries& c) {
  if (!c.refinedPeak) return locate(c, true);
  const CurvePoint& p = *c.refinedPeak;
  return Location{Interval{p.frequency, p.frequencyLow, p.frequencyHigh, p.rms.confidence, INFINITY},
                  p.runnerUp};
}

Location locate(const CurveSeries& c, bool maximum) {
  const std::vector<double> y = values(c);
  const std::size_t best = maximum ? argMax(y) : argMin(y);
  const CurvePoint& b = c.points[best];
  Location l{Interval{b.x, b.x, b.x, b.rms.confidence, INFINITY}, 1.0};
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    if (k == best) continue;
    const Interval& e = c.points[k].rms;
    const bool reaches = maximum ? mayBeLargest(e, b.rms) : e.low < b.rms.high;
    if (!reaches) continue;
    l.x.low = std::min(l.x.low, c.points[k].x);
    l.x.high = std::max(l.x.high, c.points[k].x);
    l.runnerUp = std::min(l.runnerUp, separatingPrecision(e.value, b.rms.value));
  }
  return l;
}

std::string lengthRange(const Location& l) {
  const std::string best = formatFixed(1e3 * l.x.value, 0);
  if (l.x.low == l.x.high) return best + " mm";
  return best + " mm (" + formatFixed(1e3 * l.x.low, 0) + "-" + formatFixed(1e3 * l.x.high, 0) +
         " mm within the intervals)";
}

std::vector<Interval> spreads(const std::vector<CurveSeries>& curves) {
  std::vector<Interval> out;
  const double confidence = curves.front().points.front().rms.confidence;
  for (std::size_t i = 0; i < curves.front().points.size(); ++i) {
    std::vector<double> at;
    double maxLow = -INFINITY, minHigh = INFINITY, maxHigh = -INFINITY, minLow = INFINITY;
    for (const CurveSeries& c : curves) {
      const Interval& e = c.points[i].rms;
      at.push_back(e.value);
      maxLow = std::max(maxLow, e.low);
      minHigh = std::min(minHigh, e.high);
      maxHigh = std::max(maxHigh, e.high);
      minLow = std::min(minLow, e.low);
    }
    const auto [low, high] = std::minmax_element(at.begin(), at.end());
    const double m = mean(at);
    if (!(m > 0.0)) {
      out.push_back(Interval{0.0, 0.0, 0.0, confidence, INFINITY});
      continue;
    }
    out.push_back(Interval{(*high - *low) / m, std::max(0.0, maxLow - minHigh) / m,
                           (maxHigh - minLow) / m, confidence, INFINITY});
  }
  return out;
}

Tri risesOverall(const std::vector<Location>& v) {
  bool sure = v.back().x.low > v.front().x.high;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i].x.high < v[i - 1].x.low) return Tri::No;
    sure = sure && v[i].x.low >= v[i - 1].x.high;
  }
  if (v.back().x.high <= v.front().x.low) return Tri::No;
  return sure ? Tri::Yes : Tri::Undecided;
}

std::vector<Location> optima(const std::vector<CurveSeries>& curves, std::vector<std::string>& parts) {
  std::vector<Location> out;
  for (const CurveSeries& k : curves) {
    out.push_back(locate(k, false));
    const std::vector<double> y = values(k);
    parts.push_back(k.label + ": L = " + lengthRange(out.back()) + ", " + mm(y[argMin(y)]));
  }
  return out;
}

Tally optimumRises(const std::vector<Location>& best) {
  Tally t;
  double needed = 1.0;
  for (const Location& l : best) needed = std::min(needed, l.runnerUp);
  t.add(risesOverall(best), needed);
  return t;
}

std::vector<CurveSeries> sortedBy(std::vector<CurveSeries> curves, const std::string& key) {
  std::stable_sort(curves.begin(), curves.end(), [&key](const CurveSeries& a, const CurveSeries& b) {
    return a.settings.value(key, 0.0) < b.settings.value(key, 0.0);
  });
  return curves;
}

ClaimCheck claim(int number, const char* figures, const char* statement) {
  ClaimCheck c;
  c.number = number;
  c.figures = figures;
  c.statement = statement;
  return c;
}

void setVerdict(ClaimCheck& c, const Tally& t, double confidence) {
  switch (t.verdict()) {
    case Tri::Yes: c.verdict = ClaimVerdict::Pass; break;
    case Tri::No: c.verdict = ClaimVerdict::Fail; break;
    case Tri::Undecided:
      c.verdict = ClaimVerdict::Undecided;
      c.neededPrecision = t.needed;
      c.evidence += "; the intervals overlap: deciding needs values within +-" +
                    formatValue(100.0 * t.needed, 2) + "% (" + confidenceLabel(confidence) + ")";
      break;
  }
}

namespace {

// A figure's curves of its first sweep direction when every point is done: a study stopped
// early (a signal), with a failed point or a curve without points judges nothing.
std::optional<std::vector<CurveSeries>> completeCurves(const ReproductionData& data,
                                                       const std::string& name) {
  const auto it = data.studies.find(name);
  if (it == data.studies.end()) return std::nullopt;
  const nlohmann::json& report = it->second;
  if (!report.value("summary", nlohmann::json::object()).value("complete", true)) return std::nullopt;
  std::vector<CurveSeries> all = curveSeriesOfReport(report), first;
  for (CurveSeries& c : all) {
    if (c.direction != all.front().direction) continue;
    const bool done = !c.points.empty() &&
                      std::all_of(c.points.begin(), c.points.end(),
                                  [](const CurvePoint& p) { return p.measured; });
    if (!done) return std::nullopt;
    first.push_back(std::move(c));
  }
  if (first.empty()) return std::nullopt;
  return first;
}

// The preface with its {confidence} named.
std::string withConfidence(std::string text, double confidence) {
  const std::string mark = "{confidence}";
  const std::size_t at = text.find(mark);
  if (at != std::string::npos) text.replace(at, mark.size(), confidenceLabel(confidence));
  return text;
}

}  // namespace

void judgeEach(ClaimCheck& c, const ReproductionData& data, std::initializer_list<const char*> names,
               const FigureJudge& judge, const std::string& preface, const std::string& needs) {
  std::vector<std::string> parts;
  Tally all;
  double confidence = kConfidence;
  for (const char* name : names) {
    const std::optional<std::vector<CurveSeries>> curves = completeCurves(data, name);
    if (!curves) continue;
    const std::optional<FigureVerdict> v = judge(*curves);
    if (!v) continue;
    confidence = curves->front().points.front().rms.confidence;
    all.add(v->tally);
    parts.push_back(std::string(name) + ": " + v->evidence);
  }
  if (parts.empty()) {
    c.evidence = needs + ", every point done";
    return;
  }
  c.evidence = withConfidence(preface, confidence) + list(parts);
  setVerdict(c, all, confidence);
}

}  // namespace granudamp

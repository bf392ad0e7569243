#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>

#include "number_format.hpp"
#include "output_analysis.hpp"
#include "statistics.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

struct Curve {
  std::string label;
  std::vector<double> x, y;  // as in report.json (SI); NaN for failed points
  std::vector<double> low, high;  // each y's confidence interval (y itself when absent)
  json parameters = json::object();  // the curve's swept keys, from its first point
  bool bare = false;         // a curve without particles
};

double number(const json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// The curves of the study's first sweep direction (a study may also run the other).
std::vector<Curve> curvesOf(const json& report) {
  std::vector<Curve> out;
  const json& all = report.at("curves");
  for (const json& c : all) {
    if (c.value("direction", "up") != all.front().value("direction", "up")) continue;
    Curve curve;
    curve.label = c.at("label");
    for (std::size_t i = 0; i < c.at("x").size(); ++i) {
      curve.x.push_back(c["x"][i]);
      curve.y.push_back(number(c["y"][i]));
      curve.low.push_back(c.contains("y_ci_low") ? number(c["y_ci_low"][i]) : curve.y.back());
      curve.high.push_back(c.contains("y_ci_high") ? number(c["y_ci_high"][i]) : curve.y.back());
    }
    for (const json& p : report.at("points")) {
      if (p.at("curve") != c.at("curve") || p.at("direction") != c.at("direction")) continue;
      curve.parameters = p;
      curve.bare = p.value("particle_count", -1) == 0;
      break;
    }
    out.push_back(curve);
  }
  return out;
}

// Failed points leave gaps (NaN) that no finding can be judged on.
int failedPoints(const std::vector<Curve>& curves) {
  int failed = 0;
  for (const Curve& c : curves) {
    failed += static_cast<int>(std::count_if(c.y.begin(), c.y.end(),
                                             [](double y) { return std::isnan(y); }));
  }
  return failed;
}

std::string mm(double metres) { return formatFixed(1e3 * metres, 2) + " mm"; }
std::string percent(double fraction, int digits = 0) {
  return formatFixed(100.0 * fraction, digits) + "%";
}

// A value and its confidence interval.
struct Estimate {
  double value = 0.0, low = 0.0, high = 0.0;
};

std::string mmWithInterval(const Estimate& e) {
  return formatFixed(1e3 * e.value, 2) + " mm [" + formatFixed(1e3 * e.low, 2) + ", " +
         formatFixed(1e3 * e.high, 2) + "]";
}

Estimate at(const Curve& c, std::size_t i) { return {c.y[i], c.low[i], c.high[i]}; }

// What the data say of "a < b": yes when the intervals separate that way, no when b is
// surely not above a (a tie of exact numbers is not below), undecided otherwise.
enum class Tri { Yes, No, Undecided };
Tri below(const Estimate& a, const Estimate& b) {
  if (a.high < b.low) return Tri::Yes;
  if (a.low >= b.high) return Tri::No;
  return Tri::Undecided;
}

// The relative half-width at which two values' intervals would just separate.
double separatingPrecision(double a, double b) {
  return a + b > 0.0 ? std::abs(a - b) / (a + b) : 0.0;
}

// A finding's tally: the verdict of the parts, and the precision the undecided ones need.
struct Tally {
  bool anyNo = false, anyUndecided = false;
  double needed = 1.0;  // the largest relative half-width that would decide every part
  void add(Tri t, double precision = 1.0) {
    anyNo = anyNo || t == Tri::No;
    if (t == Tri::Undecided) {
      anyUndecided = true;
      needed = std::min(needed, precision);
    }
  }
  Tri verdict() const { return anyNo ? Tri::No : anyUndecided ? Tri::Undecided : Tri::Yes; }
};

// A curve's peak: the largest value, with an interval from the largest low and high ends
// (a noisy maximum is not a maximum: a neighbour may be the true one).
Estimate peakOf(const Curve& c) {
  const std::size_t i = argMax(c.y);
  Estimate e{c.y[i], -INFINITY, -INFINITY};
  for (std::size_t k = 0; k < c.y.size(); ++k) {
    e.low = std::max(e.low, c.low[k]);
    e.high = std::max(e.high, c.high[k]);
  }
  return e;
}

// Where a curve's extremum may lie: the x of every point whose interval reaches the best
// one's (max: above the best's low end; min: below the best's high end).
struct Location {
  double x = 0.0, low = 0.0, high = 0.0;
  double runnerUp = 0.0;  // relative precision that would single the best one out
};
Location locate(const Curve& c, bool maximum) {
  const std::size_t best = maximum ? argMax(c.y) : argMin(c.y);
  Location l{c.x[best], c.x[best], c.x[best], 1.0};
  for (std::size_t k = 0; k < c.y.size(); ++k) {
    if (k == best) continue;
    const bool reaches = maximum ? c.high[k] > c.low[best] : c.low[k] < c.high[best];
    if (!reaches) continue;
    l.low = std::min(l.low, c.x[k]);
    l.high = std::max(l.high, c.x[k]);
    l.runnerUp = std::min(l.runnerUp, separatingPrecision(c.y[k], c.y[best]));
  }
  return l;
}

std::string lengthRange(const Location& l) {
  const std::string best = formatFixed(1e3 * l.x, 0);
  if (l.low == l.high) return best + " mm";
  return best + " mm (" + formatFixed(1e3 * l.low, 0) + "-" + formatFixed(1e3 * l.high, 0) +
         " mm within the intervals)";
}

// Relative spread (max - min) / mean across curves at each x, for curves on the same x, with
// its interval: at least the gap between the highest low end and the lowest high end, at
// most the widest reach of the intervals.
std::vector<Estimate> spreads(const std::vector<Curve>& curves) {
  std::vector<Estimate> out;
  for (std::size_t i = 0; i < curves.front().x.size(); ++i) {
    std::vector<double> values;
    double maxLow = -INFINITY, minHigh = INFINITY, maxHigh = -INFINITY, minLow = INFINITY;
    for (const Curve& c : curves) {
      values.push_back(c.y[i]);
      maxLow = std::max(maxLow, c.low[i]);
      minHigh = std::min(minHigh, c.high[i]);
      maxHigh = std::max(maxHigh, c.high[i]);
      minLow = std::min(minLow, c.low[i]);
    }
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    const double m = mean(values);
    if (!(m > 0.0)) {
      out.push_back({});
      continue;
    }
    out.push_back({(*high - *low) / m, std::max(0.0, maxLow - minHigh) / m, (maxHigh - minLow) / m});
  }
  return out;
}

// "Rises overall" of locations in curve order: no step surely down, and the last surely
// above the first; no when a step is surely down or the last is surely not above the first.
Tri risesOverall(const std::vector<Location>& v) {
  bool sure = v.back().low > v.front().high;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i].high < v[i - 1].low) return Tri::No;
    sure = sure && v[i].low >= v[i - 1].high;
  }
  if (v.back().high <= v.front().low) return Tri::No;
  return sure ? Tri::Yes : Tri::Undecided;
}

ClaimCheck claim(int number, const char* figures, const char* statement) {
  ClaimCheck c;
  c.number = number;
  c.figures = figures;
  c.statement = statement;
  return c;
}

// A study is judged only when all its points succeeded.
// A figure's report when every point is done: a study stopped early (a signal) or with a
// failed point judges nothing.
const json* study(const ReproductionData& data, const std::string& name) {
  const auto it = data.studies.find(name);
  if (it == data.studies.end()) return nullptr;
  const json& report = it->second;
  const std::vector<Curve> curves = curvesOf(report);
  const bool complete = report.value("summary", json::object()).value("complete", true) &&
                        std::none_of(curves.begin(), curves.end(),
                                     [](const Curve& c) { return c.x.empty(); });
  return complete && failedPoints(curves) == 0 ? &report : nullptr;
}

std::string list(const std::vector<std::string>& parts, const char* separator = "; ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// A finding judged figure by figure: it holds when it holds on every figure that was run
// and fails when it fails on one; `judge` returns nothing for a figure it cannot judge.
struct FigureVerdict {
  Tally tally;
  std::string evidence;
};
using FigureJudge = std::function<std::optional<FigureVerdict>(const std::vector<Curve>&)>;

// The claim's verdict from its tally; an undecided one's evidence ends with what it needs.
void setVerdict(ClaimCheck& c, const Tally& t) {
  switch (t.verdict()) {
    case Tri::Yes: c.verdict = ClaimVerdict::Pass; break;
    case Tri::No: c.verdict = ClaimVerdict::Fail; break;
    case Tri::Undecided:
      c.verdict = ClaimVerdict::Undecided;
      c.neededPrecision = t.needed;
      c.evidence += "; the intervals overlap: deciding needs values within +-" +
                    percent(t.needed, 1) + " (95%)";
      break;
  }
}

void judgeEach(ClaimCheck& c, const ReproductionData& data,
               std::initializer_list<const char*> names, const FigureJudge& judge,
               const std::string& preface, const std::string& needs) {
  std::vector<std::string> parts;
  Tally all;
  for (const char* name : names) {
    const json* report = study(data, name);
    if (!report) continue;
    const std::optional<FigureVerdict> v = judge(curvesOf(*report));
    if (!v) continue;
    all.anyNo = all.anyNo || v->tally.anyNo;
    all.anyUndecided = all.anyUndecided || v->tally.anyUndecided;
    if (v->tally.anyUndecided) all.needed = std::min(all.needed, v->tally.needed);
    parts.push_back(std::string(name) + ": " + v->evidence);
  }
  if (parts.empty()) {
    c.evidence = needs + ", every point done";
    return;
  }
  c.evidence = preface + list(parts);
  setVerdict(c, all);
}

ClaimCheck dampingLowersPeak(const ReproductionData& data) {
  ClaimCheck c = claim(1, "3, 5", "granular damping lowers the peak response compared with no damper");
  judgeEach(c, data, {"fig3a", "fig3b", "fig5a", "fig5b"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              const auto bare = std::find_if(curves.begin(), curves.end(),
                                             [](const Curve& k) { return k.bare; });
              if (bare == curves.end()) return std::nullopt;
              const Estimate reference = peakOf(*bare);
              FigureVerdict v{{}, "no damper " + mm(reference.value)};
              for (const Curve& k : curves) {
                if (k.bare) continue;
                const Estimate peak = peakOf(k);
                v.tally.add(below(peak, reference),
                            separatingPrecision(peak.value, reference.value));
                v.evidence += ", " + k.label + " " + mmWithInterval(peak) + " (" +
                              formatFixed(100.0 * (peak.value / reference.value - 1.0), 0) +
                              "%)";
              }
              return v;
            },
            "peak r.m.s. over f [95% interval]: ", "needs fig3a, fig3b, fig5a or fig5b");
  return c;
}

// Curves sorted by one swept parameter (mass ratio, radius).
std::vector<Curve> sortedBy(std::vector<Curve> curves, const std::string& key) {
  std::stable_sort(curves.begin(), curves.end(), [&key](const Curve& a, const Curve& b) {
    return a.parameters.value(key, 0.0) < b.parameters.value(key, 0.0);
  });
  return curves;
}

ClaimCheck responseFallsWithMassRatio(const ReproductionData& data) {
  ClaimCheck c = claim(2, "7", "the response decreases as the mass ratio increases");
  judgeEach(c, data, {"fig7"},
            [](const std::vector<Curve>& all) -> std::optional<FigureVerdict> {
              const std::vector<Curve> curves = sortedBy(all, "particles.mass_ratio");
              std::vector<std::string> holds, fails, open;
              double needed = 1.0;
              for (std::size_t i = 0; i < curves.front().x.size(); ++i) {
                // Falls at this length when each heavier bed is surely below the lighter.
                Tally here;
                for (std::size_t k = 1; k < curves.size(); ++k) {
                  here.add(below(at(curves[k], i), at(curves[k - 1], i)),
                           separatingPrecision(curves[k].y[i], curves[k - 1].y[i]));
                }
                const std::string length = formatFixed(1e3 * curves.front().x[i], 0);
                switch (here.verdict()) {
                  case Tri::Yes: holds.push_back(length); break;
                  case Tri::No: fails.push_back(length); break;
                  case Tri::Undecided:
                    open.push_back(length);
                    needed = std::min(needed, here.needed);
                    break;
                }
              }
              const double lengths = static_cast<double>(curves.front().x.size());
              FigureVerdict v;
              // Most lengths: PASS once enough hold, FAIL once too many fail for that.
              const Tri verdict =
                  static_cast<double>(holds.size()) >= kMostLengths * lengths ? Tri::Yes
                  : static_cast<double>(fails.size()) > (1.0 - kMostLengths) * lengths
                      ? Tri::No
                      : Tri::Undecided;
              v.tally.add(verdict, needed);
              v.evidence = "peak r.m.s. surely falls with lambda at " +
                           std::to_string(holds.size()) + " of " +
                           std::to_string(curves.front().x.size()) + " cavity lengths (needed " +
                           percent(kMostLengths) + ")" +
                           (fails.empty() ? "" : "; surely not at L = " + list(fails, ", ") + " mm") +
                           (open.empty() ? "" : "; undecided at L = " + list(open, ", ") + " mm");
              return v;
            },
            "", "needs fig7");
  return c;
}

// Where each curve's smallest peak response lies, in curve order.
std::vector<Location> optima(const std::vector<Curve>& curves, std::vector<std::string>& parts) {
  std::vector<Location> out;
  for (const Curve& k : curves) {
    out.push_back(locate(k, false));
    parts.push_back(k.label + ": L = " + lengthRange(out.back()) + ", " +
                    mm(k.y[argMin(k.y)]));
  }
  return out;
}

// The tally of "the optimum rises": its verdict, and the precision that would single out
// each curve's optimum.
Tally optimumRises(const std::vector<Location>& best) {
  Tally t;
  double needed = 1.0;
  for (const Location& l : best) needed = std::min(needed, l.runnerUp);
  t.add(risesOverall(best), needed);
  return t;
}

ClaimCheck optimumRisesWithMassRatio(const ReproductionData& data) {
  ClaimCheck c = claim(3, "7", "a higher mass ratio moves the optimum cavity length up");
  judgeEach(c, data, {"fig7"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              std::vector<std::string> parts;
              const std::vector<Location> best =
                  optima(sortedBy(curves, "particles.mass_ratio"), parts);
              return FigureVerdict{optimumRises(best), list(parts)};
            },
            "optimum (smallest peak r.m.s.): ", "needs fig7");
  return c;
}

std::string spreadText(const Estimate& e) {
  return percent(e.value) + " [" + percent(e.low) + ", " + percent(e.high) + "]";
}

ClaimCheck radiusMovesOptimumAndMattersWhenShort(const ReproductionData& data) {
  ClaimCheck c = claim(4, "8",
                       "a larger particle radius moves the optimum cavity length up, and matters "
                       "most at small cavity lengths");
  judgeEach(c, data, {"fig8"},
            [](const std::vector<Curve>& all) -> std::optional<FigureVerdict> {
              const std::vector<Curve> curves = sortedBy(all, "particles.radius");
              std::vector<std::string> parts;
              FigureVerdict v{optimumRises(optima(curves, parts)), ""};
              const std::vector<Estimate> spread = spreads(curves);
              const Estimate& shortest = spread.front();
              const Estimate& longest = spread.back();
              v.tally.add(below(longest, shortest),
                          separatingPrecision(longest.value, shortest.value));
              v.evidence = "optimum " + list(parts) + "; spread across radii " +
                           spreadText(shortest) + " at L = " +
                           formatFixed(1e3 * curves.front().x.front(), 0) + " mm against " +
                           spreadText(longest) + " at L = " +
                           formatFixed(1e3 * curves.front().x.back(), 0) + " mm";
              return v;
            },
            "", "needs fig8");
  return c;
}

ClaimCheck heightAndWidthMatterLittle(const ReproductionData& data) {
  ClaimCheck c = claim(5, "9", "cavity height and width have little influence");
  judgeEach(c, data, {"fig9a", "fig9b"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              const std::vector<Estimate> spread = spreads(curves);
              Estimate typical;
              bool withinIntervals = true;  // at every length the curves' intervals overlap
              for (const Estimate& e : spread) {
                typical.value += e.value / static_cast<double>(spread.size());
                typical.low += e.low / static_cast<double>(spread.size());
                typical.high += e.high / static_cast<double>(spread.size());
                withinIntervals = withinIntervals && e.low == 0.0;
              }
              // Little: the spread is within the intervals, or surely at most 10%.
              FigureVerdict v;
              const Tri little = withinIntervals || typical.high <= kLittleInfluence ? Tri::Yes
                                 : typical.low > kLittleInfluence                  ? Tri::No
                                                                                   : Tri::Undecided;
              v.tally.add(little, std::abs(typical.value - kLittleInfluence) / 2.0);
              v.evidence = spreadText(typical) +
                           (withinIntervals ? ", within the points' intervals at every length" : "");
              return v;
            },
            "spread across the curves, mean over the lengths [interval] (little: at most " +
                percent(kLittleInfluence) + " or within the intervals): ",
            "needs fig9a or fig9b");
  return c;
}

ClaimCheck acrylicPeaksLowest(const ReproductionData& data) {
  ClaimCheck c = claim(6, "3",
                       "acrylic particles give the peak at the lowest frequency of the four materials");
  judgeEach(c, data, {"fig3a", "fig3b"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              std::optional<Location> acrylic;
              std::vector<Location> others;
              std::string evidence;
              for (const Curve& k : curves) {
                if (k.bare) continue;
                const Location peak = locate(k, true);
                evidence += (evidence.empty() ? "" : ", ") + k.label + " " +
                            formatFixed(peak.x, 2) + " Hz" +
                            (peak.low == peak.high ? ""
                                                   : " (" + formatFixed(peak.low, 2) + "-" +
                                                         formatFixed(peak.high, 2) + ")");
                std::string lower = k.label;
                std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
                if (lower.find("acrylic") != std::string::npos) {
                  acrylic = peak;
                } else {
                  others.push_back(peak);
                }
              }
              if (!acrylic || others.empty()) return std::nullopt;
              // Below every other material: one it is surely not below is enough to fail.
              FigureVerdict v{{}, evidence};
              for (const Location& other : others) {
                v.tally.add(below(Estimate{acrylic->x, acrylic->low, acrylic->high},
                                  Estimate{other.x, other.low, other.high}),
                            std::min(acrylic->runnerUp, other.runnerUp));
              }
              return v;
            },
            "frequency of the largest r.m.s. (where the intervals allow it): ",
            "needs fig3a or fig3b");
  return c;
}

ClaimCheck floorContactsGrowWithLength(const ReproductionData& data) {
  ClaimCheck c = claim(7, "6", "more particles touch the cavity floor as the cavity gets longer");
  const auto a = data.floorContacts.find("fig6a"), b = data.floorContacts.find("fig6b");
  if (a == data.floorContacts.end() || b == data.floorContacts.end()) {
    c.evidence = "needs fig6a and fig6b";
    return c;
  }
  const FloorCount& longer = a->second;
  const FloorCount& shorter = b->second;
  Tally t;
  t.add(below(Estimate{shorter.mean, shorter.low, shorter.high},
              Estimate{longer.mean, longer.low, longer.high}),
        separatingPrecision(shorter.mean, longer.mean));
  const auto count = [](const FloorCount& f) {
    if (f.periods < 2) return formatFixed(f.mean, 1) + " (no interval: fewer than 2 whole periods)";
    return formatFixed(f.mean, 1) + " [" + formatFixed(f.low, 1) + ", " + formatFixed(f.high, 1) +
           "] over " + std::to_string(f.periods) + " periods";
  };
  c.evidence = "particles on the floor over the recorded frames [95% interval, a period a "
               "batch]: L = 78 mm (6a) " + count(longer) + ", L = 58 mm (6b) " + count(shorter);
  setVerdict(c, t);
  return c;
}

}  // namespace

FloorCount floorCount(std::span<const TrajectoryFrame> frames, double frequency) {
  FloorCount f;
  f.low = -INFINITY;
  f.high = INFINITY;
  if (frames.size() < 2 || !(frequency > 0.0)) return f;
  // Frames grouped by whole periods from the first (the frames are evenly spaced, each at a
  // step boundary, so the frames per period come from the spacing, not from each time); a
  // last, partial period is left out.
  const double perPeriodExact = 1.0 / (frequency * (frames[1].time - frames[0].time));
  if (!std::isfinite(perPeriodExact) || perPeriodExact < 1.0) return f;
  const auto perPeriod = static_cast<std::size_t>(std::round(perPeriodExact));
  std::vector<double> means;
  for (std::size_t begin = 0; begin + perPeriod <= frames.size(); begin += perPeriod) {
    double sum = 0.0;
    for (std::size_t i = begin; i < begin + perPeriod; ++i) sum += frames[i].floorContacts;
    means.push_back(sum / static_cast<double>(perPeriod));
  }
  f.periods = static_cast<int>(means.size());
  if (!means.empty()) f.mean = mean(means);
  if (f.periods < 2) return f;  // no interval from one period: open both ways
  // The periods' means as batches, grown as a point's are when neighbours correlate.
  const Interval m = batchMeansInterval(means, kConfidence, 2).mean;
  f.mean = m.value;
  f.low = m.low;
  f.high = m.high;
  return f;
}

const char* verdictName(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Pass: return "PASS";
    case ClaimVerdict::Fail: return "FAIL";
    case ClaimVerdict::Undecided: return "UNDECIDED";
    case ClaimVerdict::NotRun: return "not run";
  }
  return "";
}

std::vector<ClaimCheck> checkClaims(const ReproductionData& data) {
  return {dampingLowersPeak(data),          responseFallsWithMassRatio(data),
          optimumRisesWithMassRatio(data),  radiusMovesOptimumAndMattersWhenShort(data),
          heightAndWidthMatterLittle(data), acrylicPeaksLowest(data),
          floorContactsGrowWithLength(data)};
}

}  // namespace granudamp

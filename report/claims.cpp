#include "claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>

#include "number_format.hpp"
#include "statistics.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

struct Curve {
  std::string label;
  std::vector<double> x, y;  // as in report.json (SI); NaN for failed points
  json parameters;           // the curve's swept keys, from its first point
  bool bare = false;         // a curve without particles
};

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
      curve.y.push_back(c["y"][i].is_number() ? c["y"][i].get<double>()
                                              : std::numeric_limits<double>::quiet_NaN());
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

// Relative spread (max - min) / mean across curves at each x, for curves on the same x.
std::vector<double> spreads(const std::vector<Curve>& curves) {
  std::vector<double> out;
  for (std::size_t i = 0; i < curves.front().x.size(); ++i) {
    std::vector<double> at;
    for (const Curve& c : curves) at.push_back(c.y[i]);
    const auto [low, high] = std::minmax_element(at.begin(), at.end());
    const double m = mean(at);
    out.push_back(m > 0.0 ? (*high - *low) / m : 0.0);
  }
  return out;
}

bool ordered(const std::vector<double>& v, bool increasing, bool strict) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double step = increasing ? v[i] - v[i - 1] : v[i - 1] - v[i];
    if (strict ? !(step > 0.0) : !(step >= 0.0)) return false;
  }
  return true;
}

ClaimCheck claim(int number, const char* figures, const char* statement) {
  ClaimCheck c;
  c.number = number;
  c.figures = figures;
  c.statement = statement;
  return c;
}

// A study is judged only when all its points succeeded.
const json* study(const ReproductionData& data, const std::string& name) {
  const auto it = data.studies.find(name);
  if (it == data.studies.end() || failedPoints(curvesOf(it->second)) > 0) return nullptr;
  return &it->second;
}

std::string list(const std::vector<std::string>& parts, const char* separator = "; ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// A finding judged figure by figure: it holds when it holds on every figure that was run;
// `judge` returns nothing for a figure it cannot judge.
struct FigureVerdict {
  bool holds;
  std::string evidence;
};
using FigureJudge = std::function<std::optional<FigureVerdict>(const std::vector<Curve>&)>;

void judgeEach(ClaimCheck& c, const ReproductionData& data,
               std::initializer_list<const char*> names, const FigureJudge& judge,
               const std::string& preface, const std::string& needs) {
  std::vector<std::string> parts;
  bool all = true;
  for (const char* name : names) {
    const json* report = study(data, name);
    if (!report) continue;
    const std::optional<FigureVerdict> v = judge(curvesOf(*report));
    if (!v) continue;
    all = all && v->holds;
    parts.push_back(std::string(name) + ": " + v->evidence);
  }
  if (parts.empty()) {
    c.evidence = needs + ", every point done";
    return;
  }
  c.verdict = all ? ClaimVerdict::Pass : ClaimVerdict::Fail;
  c.evidence = preface + list(parts);
}

ClaimCheck dampingLowersPeak(const ReproductionData& data) {
  ClaimCheck c = claim(1, "3, 5", "granular damping lowers the peak response compared with no damper");
  judgeEach(c, data, {"fig3a", "fig3b", "fig5a", "fig5b"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              const auto bare = std::find_if(curves.begin(), curves.end(),
                                             [](const Curve& k) { return k.bare; });
              if (bare == curves.end()) return std::nullopt;
              const double reference = bare->y[argMax(bare->y)];
              FigureVerdict v{true, "no damper " + mm(reference)};
              for (const Curve& k : curves) {
                if (k.bare) continue;
                const double peak = k.y[argMax(k.y)];
                v.holds = v.holds && peak < reference;
                v.evidence += ", " + k.label + " " + mm(peak) + " (" +
                              formatFixed(100.0 * (peak / reference - 1.0), 0) + "%)";
              }
              return v;
            },
            "peak r.m.s. over f: ", "needs fig3a, fig3b, fig5a or fig5b");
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
              std::vector<std::string> holds, fails;
              for (std::size_t i = 0; i < curves.front().x.size(); ++i) {
                std::vector<double> at;
                for (const Curve& k : curves) at.push_back(k.y[i]);
                (ordered(at, false, true) ? holds : fails)
                    .push_back(formatFixed(1e3 * curves.front().x[i], 0));
              }
              const double share = static_cast<double>(holds.size()) /
                                   static_cast<double>(holds.size() + fails.size());
              return FigureVerdict{share >= kMostLengths,
                                   "peak r.m.s. falls with lambda at " +
                                       std::to_string(holds.size()) + " of " +
                                       std::to_string(holds.size() + fails.size()) +
                                       " cavity lengths" +
                                       (fails.empty() ? "" : " (not at L = " + list(fails, ", ") + " mm)")};
            },
            "", "needs fig7");
  return c;
}

// The cavity length of the smallest peak response of each curve, in curve order.
std::vector<double> optima(const std::vector<Curve>& curves, std::vector<std::string>& parts) {
  std::vector<double> out;
  for (const Curve& k : curves) {
    const std::size_t i = argMin(k.y);
    out.push_back(k.x[i]);
    parts.push_back(k.label + ": L = " + formatFixed(1e3 * k.x[i], 0) + " mm (" + mm(k.y[i]) + ")");
  }
  return out;
}

bool risesOverall(const std::vector<double>& v) {
  return ordered(v, true, false) && v.back() > v.front();
}

ClaimCheck optimumRisesWithMassRatio(const ReproductionData& data) {
  ClaimCheck c = claim(3, "7", "a higher mass ratio moves the optimum cavity length up");
  judgeEach(c, data, {"fig7"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              std::vector<std::string> parts;
              const std::vector<double> best =
                  optima(sortedBy(curves, "particles.mass_ratio"), parts);
              return FigureVerdict{risesOverall(best), list(parts)};
            },
            "optimum (smallest peak r.m.s.): ", "needs fig7");
  return c;
}

ClaimCheck radiusMovesOptimumAndMattersWhenShort(const ReproductionData& data) {
  ClaimCheck c = claim(4, "8",
                       "a larger particle radius moves the optimum cavity length up, and matters "
                       "most at small cavity lengths");
  judgeEach(c, data, {"fig8"},
            [](const std::vector<Curve>& all) -> std::optional<FigureVerdict> {
              const std::vector<Curve> curves = sortedBy(all, "particles.radius");
              std::vector<std::string> parts;
              const std::vector<double> best = optima(curves, parts);
              const std::vector<double> spread = spreads(curves);
              return FigureVerdict{
                  risesOverall(best) && spread.front() > spread.back(),
                  "optimum " + list(parts) + "; spread across radii " +
                      formatFixed(100.0 * spread.front(), 0) + "% at L = " +
                      formatFixed(1e3 * curves.front().x.front(), 0) + " mm against " +
                      formatFixed(100.0 * spread.back(), 0) + "% at L = " +
                      formatFixed(1e3 * curves.front().x.back(), 0) + " mm"};
            },
            "", "needs fig8");
  return c;
}

ClaimCheck heightAndWidthMatterLittle(const ReproductionData& data) {
  ClaimCheck c = claim(5, "9", "cavity height and width have little influence");
  judgeEach(c, data, {"fig9a", "fig9b"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              const std::vector<double> spread = spreads(curves);
              const double typical = mean(spread);
              return FigureVerdict{
                  typical <= kLittleInfluence,
                  formatFixed(100.0 * typical, 1) + "% (at most " +
                      formatFixed(100.0 * *std::max_element(spread.begin(), spread.end()), 1) + "%)"};
            },
            "spread across the curves, mean over the lengths (little: at most " +
                formatFixed(100.0 * kLittleInfluence, 0) + "%): ",
            "needs fig9a or fig9b");
  return c;
}

ClaimCheck acrylicPeaksLowest(const ReproductionData& data) {
  ClaimCheck c = claim(6, "3",
                       "acrylic particles give the peak at the lowest frequency of the four materials");
  judgeEach(c, data, {"fig3a", "fig3b"},
            [](const std::vector<Curve>& curves) -> std::optional<FigureVerdict> {
              std::optional<double> acrylic;
              double others = std::numeric_limits<double>::infinity();
              std::string evidence;
              for (const Curve& k : curves) {
                if (k.bare) continue;
                const double f = k.x[argMax(k.y)];
                evidence += (evidence.empty() ? "" : ", ") + k.label + " " + formatFixed(f, 2) + " Hz";
                std::string lower = k.label;
                std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
                if (lower.find("acrylic") != std::string::npos) {
                  acrylic = f;
                } else {
                  others = std::min(others, f);
                }
              }
              if (!acrylic) return std::nullopt;
              return FigureVerdict{*acrylic < others, evidence};
            },
            "frequency of the largest r.m.s.: ", "needs fig3a or fig3b");
  return c;
}

ClaimCheck floorContactsGrowWithLength(const ReproductionData& data) {
  ClaimCheck c = claim(7, "6", "more particles touch the cavity floor as the cavity gets longer");
  const auto a = data.floorContacts.find("fig6a"), b = data.floorContacts.find("fig6b");
  if (a == data.floorContacts.end() || b == data.floorContacts.end()) {
    c.evidence = "needs fig6a and fig6b";
    return c;
  }
  c.verdict = a->second > b->second ? ClaimVerdict::Pass : ClaimVerdict::Fail;
  c.evidence = "particles on the floor, mean over the recorded frames: L = 78 mm (6a) " +
               formatFixed(a->second, 1) + ", L = 58 mm (6b) " + formatFixed(b->second, 1);
  return c;
}

}  // namespace

const char* verdictName(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Pass: return "PASS";
    case ClaimVerdict::Fail: return "FAIL";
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

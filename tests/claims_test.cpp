// The paper's findings (report/claims) checked on synthetic studies built to pass and to fail
// each one, and the floor count over whole periods that finding 7 judges.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "claims.hpp"
#include "output_analysis.hpp"
#include "synthetic_report.hpp"

namespace granudamp {
namespace {

using nlohmann::json;
using testing::kFrequencies;
using testing::report;
using testing::SyntheticCurve;

ClaimVerdict verdict(const ReproductionData& data, int number) {
  for (const ClaimCheck& c : checkClaims(data)) {
    if (c.number == number) return c.verdict;
  }
  return ClaimVerdict::NotRun;
}

const std::vector<double> kLengths = {0.05, 0.07, 0.09};

TEST(Claims, NothingRunIsNotRun) {
  for (const ClaimCheck& c : checkClaims({})) {
    EXPECT_EQ(c.verdict, ClaimVerdict::NotRun) << c.number;
    EXPECT_NE(c.evidence.find("needs"), std::string::npos);
  }
}

TEST(Claims, DampingLowersThePeak) {
  ReproductionData data;
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 50e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 5e-3, 2e-3}}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Pass);
  data.studies["fig3a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5e-3, 2e-3}, 0},
                                  {"lead", {}, kFrequencies, {1e-3, 6e-3, 2e-3}}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Fail);  // one figure against it is enough
}

ClaimCheck finding(const ReproductionData& data, int number) {
  for (const ClaimCheck& c : checkClaims(data)) {
    if (c.number == number) return c;
  }
  return {};
}

TEST(Claims, OverlappingIntervalsLeaveAFindingUndecided) {
  ReproductionData data;
  // Damped peak 5.0 mm +-3% against the bare 5.5 mm: separated, PASS.
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5.5e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 5.0e-3, 2e-3}, 200,
                                   0.03}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Pass);
  // +-12%: the damped interval reaches above 5.5 mm, so nothing is shown either way; it
  // takes +-4.8% (0.5 / 10.5) to separate them.
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5.5e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 5.0e-3, 2e-3}, 200,
                                   0.12}});
  const ClaimCheck open = finding(data, 1);
  EXPECT_EQ(open.verdict, ClaimVerdict::Undecided);
  EXPECT_NEAR(open.neededPrecision, 0.5 / 10.5, 1e-12);
  EXPECT_NE(open.evidence.find("+-4.8%"), std::string::npos) << open.evidence;
  // Damped wholly above the bare peak, whatever the intervals: FAIL.
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5.5e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 7.0e-3, 2e-3}, 200,
                                   0.05}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Fail);
}

TEST(Claims, LittleInfluenceWithinTheIntervalsPasses) {
  ReproductionData data;
  // Spreads of 15% that the points' +-10% intervals cover: little by any measure.
  data.studies["fig9a"] = report({{"H = 33", {}, kLengths, {5.0e-3, 4.0e-3, 4.5e-3}, 200, 0.1},
                                  {"H = 48", {}, kLengths, {5.75e-3, 4.6e-3, 5.2e-3}, 200, 0.1}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Pass);
  // The same spread with +-1% intervals is surely above 10%: FAIL.
  data.studies["fig9a"] = report({{"H = 33", {}, kLengths, {5.0e-3, 4.0e-3, 4.5e-3}, 200, 0.01},
                                  {"H = 48", {}, kLengths, {5.75e-3, 4.6e-3, 5.2e-3}, 200, 0.01}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Fail);
}

TEST(Claims, ResponseAndOptimumAgainstMassRatio) {
  ReproductionData data;
  const auto curve = [](double lambda, std::vector<double> y) {
    return SyntheticCurve{"lambda", {{"particles.mass_ratio", lambda}}, kLengths, std::move(y)};
  };
  // Listed out of order on purpose: the checks sort by the mass ratio.
  auto a = curve(0.138, {5e-3, 4e-3, 3e-3});
  auto b = curve(0.092, {7e-3, 6e-3, 7e-3});
  auto c = curve(0.115, {6e-3, 5e-3, 5.5e-3});
  a.label = "a", b.label = "b", c.label = "c";
  data.studies["fig7"] = report({a, b, c});
  EXPECT_EQ(verdict(data, 2), ClaimVerdict::Pass);  // ordered at every length
  EXPECT_EQ(verdict(data, 3), ClaimVerdict::Pass);  // optima at 70, 70, 90 mm
  a.y = {8e-3, 4e-3, 9e-3};  // above lambda = 0.115 at 50 and 90 mm, its optimum at 70 mm
  data.studies["fig7"] = report({a, b, c});
  EXPECT_EQ(verdict(data, 2), ClaimVerdict::Fail);
  EXPECT_EQ(verdict(data, 3), ClaimVerdict::Fail);  // optima 70, 70, 70: not up
}

// A study stopped before its first point (a SIGTERM'd reproduce) has curves without points:
// its findings are not run, and judging them throws nothing.
TEST(Claims, CurvesWithoutPointsAreNotRun) {
  ReproductionData data;
  json stopped = {{"points", json::array()}, {"curves", json::array()}};
  for (const char* label : {"lambda = 0.092", "lambda = 0.115"}) {
    stopped["curves"].push_back({{"label", label}, {"curve", label}, {"direction", "up"},
                                 {"x", json::array()}, {"y", json::array()}});
  }
  data.studies["fig7"] = stopped;
  EXPECT_EQ(verdict(data, 2), ClaimVerdict::NotRun);
  EXPECT_EQ(verdict(data, 3), ClaimVerdict::NotRun);
}

TEST(Claims, RadiusMovesTheOptimumAndMattersWhenShort) {
  ReproductionData data;
  const auto curve = [](const char* label, double r, std::vector<double> y) {
    return SyntheticCurve{label, {{"particles.radius", r}}, kLengths, std::move(y)};
  };
  data.studies["fig8"] = report({curve("r = 3", 0.003, {4e-3, 3e-3, 4e-3}),
                                 curve("r = 6.5", 0.0065, {9e-3, 5e-3, 4e-3})});
  EXPECT_EQ(verdict(data, 4), ClaimVerdict::Pass);
  // The optimum moves up, but the radius matters as much at the longest cavity.
  data.studies["fig8"] = report({curve("r = 3", 0.003, {4e-3, 3e-3, 4e-3}),
                                 curve("r = 6.5", 0.0065, {5e-3, 4e-3, 2e-3})});
  EXPECT_EQ(verdict(data, 4), ClaimVerdict::Fail);
}

TEST(Claims, HeightAndWidthMatterLittle) {
  ReproductionData data;
  data.studies["fig9a"] = report({{"H = 33", {}, kLengths, {5.0e-3, 4.0e-3, 4.5e-3}},
                                  {"H = 38", {}, kLengths, {5.2e-3, 4.1e-3, 4.4e-3}},
                                  {"H = 48", {}, kLengths, {4.9e-3, 4.2e-3, 4.6e-3}}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Pass);  // spreads 6%, 5%, 4.4%
  data.studies["fig9b"] = report({{"W = 33", {}, kLengths, {5e-3, 4e-3, 4.5e-3}},
                                  {"W = 48", {}, kLengths, {7e-3, 5e-3, 5.5e-3}}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Fail);  // 33%, 22%, 20%
}

TEST(Claims, AcrylicPeaksAtTheLowestFrequency) {
  ReproductionData data;
  data.studies["fig3a"] = report({{"no damper", {}, kFrequencies, {1e-3, 9e-3, 1e-3}, 0},
                                  {"lead", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {3e-3, 2e-3, 1e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Pass);
  data.studies["fig3a"] = report({{"lead", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {1e-3, 2e-3, 3e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Fail);  // acrylic's peak surely above lead's
  // A tie on the grid is undecided (a finer look decides it), not a contradiction.
  data.studies["fig3a"] = report({{"lead", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {1e-3, 2e-3, 1e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Undecided);
  // Surely above one metal fails it, even when another metal's peak may lie anywhere from 10
  // to 12 Hz (judged against that one alone it would be undecided).
  data.studies["fig3a"] = report({{"lead", {}, kFrequencies, {2.9e-3, 3e-3, 2.9e-3}, 200, 0.05},
                                  {"steel", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {1e-3, 1e-3, 3e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Fail);
}

// A curve that keeps the base case's material is of that material (fig3a's acrylic curve sets
// only its mass ratio): judged as acrylic, not left out.
TEST(Claims, ACurveKeepingTheBasesMaterialIsOfIt) {
  ReproductionData data;
  json r = report({{"lead", {{"particles.material", "lead"}}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                   {"acrylic resin", {{"particles.mass_ratio", 0.092}}, kFrequencies, {3e-3, 2e-3, 1e-3}}});
  r["study"] = {{"base_case", {{"particles", {{"material", "acrylic"}, {"radius", 0.003}}}}}};
  data.studies["fig3a"] = r;
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Pass) << finding(data, 6).evidence;
  r["study"]["base_case"]["particles"]["material"] = "steel";
  data.studies["fig3a"] = r;
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::NotRun) << "no acrylic curve";
}

// A refined peak (the curve's `peak`) decides where the grid ties: every curve peaks at
// 11 Hz on the grid, and the refined frequencies' intervals say which is lower; where they
// overlap, the precision that would single the peaks out is what deciding needs.
TEST(Claims, AcrylicIsJudgedOnTheRefinedPeaks) {
  const auto refined = [](double f, double low, double high, double runnerUp) {
    return json{{"frequency", f},          {"frequency_low", low}, {"frequency_high", high},
                {"rms_displacement", 3e-3}, {"rms_ci_low", 2.9e-3}, {"rms_ci_high", 3.1e-3},
                {"runner_up_precision", runnerUp}};
  };
  const auto study = [&](const json& acrylic, const json& lead) {
    json r = report({{"lead", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                     {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies,
                      {1e-3, 3e-3, 1e-3}}});
    r["curves"][0]["peak"] = lead;
    r["curves"][1]["peak"] = acrylic;
    return r;
  };
  ReproductionData data;
  data.studies["fig3a"] = study(refined(10.9, 10.85, 10.95, 0.02), refined(11.1, 11.05, 11.2, 0.03));
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Pass);
  data.studies["fig3a"] = study(refined(11.2, 11.15, 11.25, 0.02), refined(11.0, 10.9, 11.1, 0.03));
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Fail);
  data.studies["fig3a"] = study(refined(11.0, 10.9, 11.1, 0.02), refined(11.05, 11.0, 11.2, 0.03));
  const ClaimCheck open = finding(data, 6);
  EXPECT_EQ(open.verdict, ClaimVerdict::Undecided);
  EXPECT_NEAR(open.neededPrecision, 0.02, 1e-12);
  EXPECT_NE(open.evidence.find("acrylic resin 11.00 Hz (10.90-11.10)"), std::string::npos)
      << open.evidence;
}

// Frames at the given times with the given floor counts.
std::vector<TrajectoryFrame> frames(const std::vector<double>& times,
                                    const std::vector<int>& counts) {
  std::vector<TrajectoryFrame> out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    TrajectoryFrame& f = out.emplace_back();
    f.time = times[i];
    f.floorContacts = counts[i];
  }
  return out;
}

// Counts at 4 frames a period, the times a rounding off the grid (frames sit on step
// boundaries): the interval comes from the periods' means, not from the frames, which swing
// with the phase. Periods' means 30, 40, 30, 40: lag-1 autocorrelation -0.75, so no
// inflation, and the interval is mean +- t(3) s / 2 with s = 5.77.
TEST(Claims, FloorCountIsJudgedOverWholePeriods) {
  std::vector<double> times;
  std::vector<int> counts;
  const int pattern[] = {10, 50, 20, 60};  // per period: 10, 50, 10, 50 then 20, 60, 20, 60
  for (int i = 0; i < 17; ++i) {
    times.push_back(0.25 * i + (i % 3 == 1 ? 1e-9 : -1e-9));
    counts.push_back(i == 16 ? 99 : pattern[(i / 4) % 2 * 2 + i % 2]);  // the last: partial
  }
  const FloorCount f = floorCount(frames(times, counts), 1.0, 0.078);
  EXPECT_EQ(f.periods, 4);
  EXPECT_DOUBLE_EQ(f.count.value, 35.0);
  const double s = std::sqrt(4.0 * 25.0 / 3.0);
  const double half = studentTQuantile(0.975, 3) * s / 2.0;
  EXPECT_NEAR(f.count.low, 35.0 - half, 1e-9);
  EXPECT_NEAR(f.count.high, 35.0 + half, 1e-9);
}

// Less than two whole periods, or frames with no spacing: no interval, so no verdict.
TEST(Claims, FloorCountWithoutTwoPeriodsDecidesNothing) {
  const std::vector<double> times = {0.0, 0.25, 0.5, 0.75, 1.0, 1.25};
  const std::vector<int> counts = {10, 50, 10, 50, 20, 60};
  const FloorCount one = floorCount(frames(times, counts), 1.0, 0.078);
  EXPECT_EQ(one.periods, 1);
  EXPECT_DOUBLE_EQ(one.count.value, 30.0);
  EXPECT_FALSE(one.count.exists());
  const std::vector<double> same = {0.5, 0.5, 0.5};
  const std::vector<int> three = {1, 2, 3};
  const FloorCount none = floorCount(frames(same, three), 1.0, 0.058);
  EXPECT_EQ(none.periods, 0);
  ReproductionData data;
  data.floorContacts = {{"fig6a", one}, {"fig6b", none}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Undecided);
}

FloorCount count(double mean, double half) {
  return {Interval{mean, mean - half, mean + half, 0.95, 3.0}, 4, 0.078};
}

TEST(Claims, FloorContactsGrowWithTheLength) {
  ReproductionData data;
  data.floorContacts = {{"fig6a", count(37.0, 2.0)}, {"fig6b", count(31.9, 2.0)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Pass);
  data.floorContacts = {{"fig6a", count(30.0, 0.5)}, {"fig6b", count(31.9, 0.5)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Fail);
  data.floorContacts = {{"fig6a", count(37.0, 4.0)}, {"fig6b", count(31.9, 4.0)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Undecided);
  data.floorContacts = {{"fig6a", count(30.0, 0.5)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::NotRun);
}

}  // namespace
}  // namespace granudamp

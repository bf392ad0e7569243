// study/bench_ladders: a ladder's arithmetic on made-up samples (pooled seeds, errors against
// the reference and their intervals, responses and their peaks, the Pareto front, failed rungs).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bench_ladders.hpp"
#include "distributions.hpp"

namespace granudamp {
namespace {

// Seeds' r.m.s. values as runs report them: the roots of a mean-square interval of
// +-2 `relative` (95%, 20 batches), so about +-`relative` on the r.m.s.
BenchResult rung(const std::string& label, const std::vector<std::vector<double>>& seedValues,
                 double seconds, double relative = 0.0) {
  BenchResult r;
  r.rung.label = label;
  r.rung.reference = label == "reference";
  int seed = 1;
  for (const std::vector<double>& v : seedValues) {
    BenchSample s;
    s.seed = seed++;
    for (const double value : v) {
      s.values.push_back(Interval{value, value * std::sqrt(1.0 - 2.0 * relative),
                                  value * std::sqrt(1.0 + 2.0 * relative), 0.95, 19.0});
    }
    s.seconds = seconds;
    s.particleSteps = 1e6 * seconds;
    r.samples.push_back(std::move(s));
  }
  return r;
}

// The ladder's arithmetic on made-up samples: pooled seeds, errors against the reference,
// the Pareto front, the cheapest rung within a tolerance. Runs with zero-width intervals
// pool into the interval that just holds their means.
TEST(BenchLadder, ErrorsIntervalsAndParetoFront) {
  BenchLadder l;
  l.name = "scene";
  l.results.push_back(rung("reference", {{1.00}, {1.02}}, 10.0));  // 1.01 in [1.00, 1.02]
  l.results.push_back(rung("close", {{1.03}, {1.03}}, 5.0));       // 2% off, no spread
  l.results.push_back(rung("far", {{1.21}, {1.21}}, 1.0));         // 19.8% off, cheapest
  l.results.push_back(rung("dominated", {{1.11}, {1.11}}, 6.0));   // slower and worse than close
  judgeLadder(l);
  // The reference: the root of the mean square, its interval the hull [1.00, 1.02].
  const double reference = std::sqrt(0.5 * (1.0 + 1.02 * 1.02));
  EXPECT_NEAR(l.results[0].relativeHalfWidth, 0.01 / reference, 1e-12);
  EXPECT_NEAR(l.results[1].error, (1.03 - reference) / reference, 1e-12);
  EXPECT_NEAR(l.results[1].uncertainty, 0.01 / reference, 1e-12);  // hypot(0, reference's)
  EXPECT_TRUE(l.results[1].resolved);
  EXPECT_NEAR(l.results[2].error, (1.21 - reference) / reference, 1e-12);
  EXPECT_TRUE(l.results[0].pareto);
  EXPECT_TRUE(l.results[1].pareto);
  EXPECT_TRUE(l.results[2].pareto);
  EXPECT_FALSE(l.results[3].pareto);
  EXPECT_EQ(cheapestWithin(l, 0.05), 1);   // 1.98% + 0.99% <= 5%
  EXPECT_EQ(cheapestWithin(l, 0.025), 0);  // only the reference (0 + 0.99%)
  EXPECT_EQ(cheapestWithin(l, 0.005), -1);
  EXPECT_DOUBLE_EQ(l.results[1].particleStepsPerSecond, 1e6);
}

// The points' own intervals decide: a rung 2% off the reference, each seed known to +-3%, is
// not told from it (two seeds pooled: hypot(2.1%, 0.7%) = 2.2% > 2%); known to +-1%, it is.
TEST(BenchLadder, ErrorIsJudgedAgainstTheCombinedIntervals) {
  BenchLadder l;
  l.name = "scene";
  l.results.push_back(rung("reference", {{1.0}, {1.0}}, 10.0, 0.01));
  l.results.push_back(rung("noisy", {{1.02}, {1.02}}, 1.0, 0.03));
  l.results.push_back(rung("precise", {{1.02}, {1.02}}, 2.0, 0.01));
  judgeLadder(l);
  // Two seeds whose mean squares are known to +-2 relative (dof 19 each) pool to
  // +-2 relative t_38 / t_19 / sqrt 2 on the mean square (Welch: dof 38), then the root.
  const double t19 = studentTQuantile(0.975, 19), t38 = studentTQuantile(0.975, 38);
  const auto pooledHalf = [&](double value, double relative) {
    const double square = 2.0 * relative * t38 / t19 / std::sqrt(2.0);
    return value * 0.5 * (std::sqrt(1.0 + square) - std::sqrt(1.0 - square));
  };
  const double refHalf = pooledHalf(1.0, 0.01);
  EXPECT_NEAR(l.results[0].relativeHalfWidth, refHalf, 1e-12);
  EXPECT_NEAR(l.results[1].error, 0.02, 1e-12);
  EXPECT_NEAR(l.results[1].uncertainty, std::hypot(pooledHalf(1.02, 0.03), refHalf), 1e-12);
  EXPECT_FALSE(l.results[1].resolved);
  EXPECT_NEAR(l.results[2].uncertainty, std::hypot(pooledHalf(1.02, 0.01), refHalf), 1e-12);
  EXPECT_TRUE(l.results[2].resolved);
  EXPECT_EQ(cheapestWithin(l, 0.04), 2);  // noisy: 2% + 2.2% > 4%; precise: 2% + 1% <= 4%
}

// A response: the error is the larger of the curve's mean deviation and the peak's, and the
// peak frequency moves with the mean curve's maximum.
TEST(BenchLadder, ResponseCountsThePeak) {
  BenchLadder l;
  l.name = "response";
  l.x = {11.0, 11.5, 12.0};
  l.results.push_back(rung("reference", {{1.0, 2.0, 1.0}}, 10.0));
  l.results.push_back(rung("shifted", {{1.0, 1.0, 2.4}}, 1.0));
  judgeLadder(l);
  const BenchResult& r = l.results[1];
  EXPECT_NEAR(r.curveError, (0.0 + 0.5 + 1.4) / 3.0, 1e-12);
  EXPECT_NEAR(r.peakError, 0.2, 1e-12);
  EXPECT_NEAR(r.error, r.curveError, 1e-12);
  EXPECT_DOUBLE_EQ(r.peakFrequency, 12.0);
  EXPECT_DOUBLE_EQ(r.peakFrequencyError, 0.5);
}

// The peak's error larger than the curve's: the error is the peak's, and the bound the larger
// of the two bounds. Curve: deviations 0, 5%, 0 (mean 1.67%) at +-1% per point; peak: 5% off,
// where the points are known to +-1% too, so the peak's bound (5% + 1.41%) rules.
TEST(BenchLadder, ResponseBoundIsTheLargerOfCurveAndPeak) {
  BenchLadder l;
  l.name = "response";
  l.x = {11.0, 11.5, 12.0};
  l.results.push_back(rung("reference", {{1.0, 2.0, 1.0}}, 10.0, 0.01));
  l.results.push_back(rung("low peak", {{1.0, 1.9, 1.0}}, 1.0, 0.01));
  judgeLadder(l);
  const BenchResult& r = l.results[1];
  EXPECT_NEAR(r.curveError, 0.05 / 3.0, 1e-12);
  EXPECT_NEAR(r.peakError, 0.05, 1e-12);
  EXPECT_NEAR(r.error, 0.05, 1e-12);
  // Half-widths over the reference's peak; one seed: each rung's own root interval.
  const double half = 0.5 * (std::sqrt(1.02) - std::sqrt(0.98));
  const double peakUncertainty = std::hypot(1.9 * half, 2.0 * half) / 2.0;
  EXPECT_NEAR(r.error + r.uncertainty, 0.05 + peakUncertainty, 1e-12);
  EXPECT_TRUE(r.resolved);
  EXPECT_EQ(cheapestWithin(l, 0.06), 0);  // 5% + 1.4% > 6%: only the reference
}

// A rung with a failed seed is failed: never on the front, never chosen.
TEST(BenchLadder, FailedRungsAreNeitherOnTheFrontNorChosen) {
  BenchLadder l;
  l.name = "scene";
  l.results.push_back(rung("reference", {{1.0}, {1.0}}, 10.0));
  l.results.push_back(rung("unstable", {{1.0}, {1.0}}, 0.5));
  l.results[1].samples[1].failure = "unstable simulation: ...";
  judgeLadder(l);
  EXPECT_TRUE(l.results[1].failed);
  EXPECT_FALSE(l.results[1].pareto);
  EXPECT_EQ(cheapestWithin(l, 0.5), 0);
}

}  // namespace
}  // namespace granudamp

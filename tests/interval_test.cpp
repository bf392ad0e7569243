// engine/statistics/interval: a band's r.m.s. (bandRms) from its points' intervals.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "distributions.hpp"
#include "interval.hpp"

namespace granudamp {
namespace {

// Two points a hertz apart, 3 and 4 (+-0.1, normal intervals): the trapezoid's mean square is
// 12.5, and the interval sqrt((0.5 3 0.1)^2 + (0.5 4 0.1)^2) / sqrt(12.5) = 0.25 / 3.5355
// either side (z cancels: the points' and the band's are at the same confidence).
TEST(BandRms, IsTheRootOfTheTrapezoidMeanSquareWithThePointsErrorsPropagated) {
  const std::vector<double> f = {11.0, 12.0};
  const std::vector<Interval> rms = {{3.0, 2.9, 3.1, 0.95, INFINITY}, {4.0, 3.9, 4.1, 0.95, INFINITY}};
  const Interval band = bandRms(f, rms);
  EXPECT_NEAR(band.value, std::sqrt(12.5), 1e-12);
  EXPECT_NEAR(band.high - band.value, 0.25 / std::sqrt(12.5), 1e-9);
  EXPECT_NEAR(band.value - band.low, 0.25 / std::sqrt(12.5), 1e-9);
  // Uneven spacing weighs each point by half its two gaps: 1 at 10 Hz, 2 at 11, 1 at 13:
  // (0.5 1 + 1.5 4 + 1 1) / 3 = 2.5.
  const std::vector<double> uneven = {10.0, 11.0, 13.0};
  const std::vector<Interval> levels = {{1.0, 1.0, 1.0}, {2.0, 2.0, 2.0}, {1.0, 1.0, 1.0}};
  const Interval b = bandRms(uneven, levels);
  EXPECT_NEAR(b.value, std::sqrt(2.5), 1e-12);
  EXPECT_FALSE(b.exists());  // exact points: no interval
  EXPECT_EQ(b.low, b.value);
}

// t intervals of 4 dof each: a point's standard error is its half-width over t_4, and the
// band's interval is t at the terms' Welch-Satterthwaite dof, not the normal's 1.96.
TEST(BandRms, TIntervalsArePropagatedAsStandardErrorsAtWelchsDof) {
  const std::vector<double> f = {11.0, 12.0};
  const std::vector<Interval> rms = {{3.0, 2.9, 3.1, 0.95, 4.0}, {4.0, 3.9, 4.1, 0.95, 4.0}};
  const Interval band = bandRms(f, rms);
  const double se = 0.1 / studentTQuantile(0.975, 4), b = std::sqrt(12.5);
  const double a3 = 0.5 * 3.0 / b * se, a4 = 0.5 * 4.0 / b * se;  // weights 1/2, W = 1
  const double variance = a3 * a3 + a4 * a4;
  const double dof = variance * variance / ((a3 * a3 * a3 * a3 + a4 * a4 * a4 * a4) / 4.0);
  EXPECT_NEAR(band.dof, dof, 1e-9);
  EXPECT_GT(band.dof, 4.0);
  EXPECT_NEAR(band.halfWidth(),
              studentTQuantile(0.975, static_cast<int>(dof)) * std::sqrt(variance), 1e-12);
}

}  // namespace
}  // namespace granudamp

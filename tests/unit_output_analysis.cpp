// The output analysis on series whose answers are known: quantiles against tables, the
// interval's coverage on AR(1) series, MSER on a decay, and the pooling of starts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "output_analysis.hpp"

namespace granudamp {
namespace {

TEST(Quantiles, MatchTheTables) {
  EXPECT_NEAR(normalQuantile(0.975), 1.959964, 1e-6);
  EXPECT_NEAR(normalQuantile(0.95), 1.644854, 1e-6);
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(normalQuantile(0.001), -3.090232, 1e-6);
  // Student's t, two-sided 95%: 12.706, 4.303, 2.571, 2.228, 2.042 (any table).
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.3027, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 5), 2.5706, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 10), 2.2281, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 30), 2.0423, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.995, 4), 4.6041, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.025, 7), -2.3646, 1e-4);
}

TEST(ChiSquare, QuantilesMatchTheTables) {
  EXPECT_NEAR(chiSquareQuantile(0.975, 10), 20.4832, 1e-4);
  EXPECT_NEAR(chiSquareQuantile(0.025, 10), 3.24697, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.975, 100), 129.561, 1e-3);
  EXPECT_NEAR(chiSquareQuantile(0.025, 100), 74.2219, 1e-4);
  EXPECT_NEAR(chiSquareQuantile(0.95, 1), 3.841459, 1e-6);
  // Two dof: an exponential of mean 2, whose quantile is -2 log(1 - p); a fractional dof too.
  for (const double p : {0.001, 0.3, 0.5, 0.9, 0.999}) {
    EXPECT_NEAR(chiSquareQuantile(p, 2.0), -2.0 * std::log1p(-p), 1e-10);
    EXPECT_NEAR(chiSquareCdf(chiSquareQuantile(p, 37.8), 37.8), p, 1e-12);
  }
}

// Fraction of `series` AR(1) series x_i = mean + phi x_{i-1} + e_i (stationary start) whose
// 95% interval holds the mean.
double coverage(double phi, int length, int series, unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise;
  const double mean = 10.0;
  int covered = 0;
  std::vector<double> x(length);
  for (int s = 0; s < series; ++s) {
    double v = noise(random) / std::sqrt(1.0 - phi * phi);
    for (double& xi : x) {
      v = phi * v + noise(random);
      xi = mean + v;
    }
    const Interval m = batchMeansInterval(x, 0.95).mean;
    covered += m.low <= mean && mean <= m.high;
  }
  return static_cast<double>(covered) / series;
}

TEST(BatchMeans, CoversTheMeanOfIndependentSeriesAtTheirLevel) {
  // 1,000 series: the binomial standard error of a 95% coverage is 0.7%.
  EXPECT_NEAR(coverage(0.0, 100, 1000, 1), 0.95, 0.02);
}

TEST(BatchMeans, CoversTheMeanOfCorrelatedSeries) {
  // Correlated blocks, as a lightly damped response gives: without growing the batches a
  // phi = 0.8 series is covered some 60% of the time.
  EXPECT_NEAR(coverage(0.5, 400, 1000, 2), 0.95, 0.02);
  EXPECT_NEAR(coverage(0.8, 400, 1000, 3), 0.95, 0.025);
}

TEST(BatchMeans, GrowsBatchesUntilTheyAreIndependent) {
  std::mt19937_64 random(4);
  std::normal_distribution<double> noise;
  std::vector<double> x(800);
  double v = 0.0;
  for (double& xi : x) xi = v = 0.9 * v + noise(random);
  const MeanInterval m = batchMeansInterval(x, 0.95);
  EXPECT_GE(m.batchSize, 4);  // correlation time (1 + phi) / (1 - phi) = 19
  EXPECT_TRUE(m.independentBatches);
  EXPECT_EQ(m.batches, 800 / m.batchSize);
  // Too short to tell: no batch size passes, and the estimate says so.
  const MeanInterval shortOne = batchMeansInterval(std::span(x).first(30), 0.95);
  EXPECT_FALSE(shortOne.independentBatches);
}

// Lag-1 autocorrelation of a series, the textbook estimate (an independent copy of the one
// batchMeansInterval uses).
double lagOne(std::span<const double> x) {
  double mean = 0.0;
  for (const double v : x) mean += v / static_cast<double>(x.size());
  double lagged = 0.0, spread = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    spread += (x[i] - mean) * (x[i] - mean);
    if (i > 0) lagged += (x[i] - mean) * (x[i - 1] - mean);
  }
  return lagged / spread;
}

TEST(BatchMeans, BlocksCorrelatedBeyondTheLagOneBoundAreBatched) {
  // 400 blocks whose lag-1 correlation lies between the bound z_0.95 / sqrt(400) = 0.082
  // and twice it: single blocks are not independent, so batches of two or more are used.
  std::mt19937_64 random(11);
  std::normal_distribution<double> noise;
  std::vector<double> x(400);
  double v = 0.0;
  for (double& xi : x) xi = 1.0 + (v = 0.12 * v + noise(random));
  const double bound = normalQuantile(0.95) / std::sqrt(400.0);
  const double r1 = lagOne(x);
  ASSERT_GT(r1, bound);
  ASSERT_LT(r1, 2.0 * bound);
  EXPECT_GE(batchMeansInterval(x, 0.95).batchSize, 2);
}

// Independent blocks (alternating +-1 about 10, lag-1 correlation near -1, so single blocks
// are batches) with a step of `step` at the middle: the halves' means differ by the step.
MeanInterval steppedSeries(double step) {
  std::vector<double> x(400);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 10.0 + (i % 2 == 0 ? 1.0 : -1.0) + (i >= x.size() / 2 ? step : 0.0);
  }
  return batchMeansInterval(x, 0.95);
}

TEST(BatchMeans, ADriftBeyondTwoHalfWidthsIsNotStationary) {
  // A step of three half-widths is drift; one of one and a half is not.
  const MeanInterval three = steppedSeries(0.298);
  ASSERT_EQ(three.batchSize, 1);
  EXPECT_NEAR(three.drift / three.halfWidth(), 3.0, 0.1);
  EXPECT_FALSE(three.stationary);
  const MeanInterval oneAndHalf = steppedSeries(0.148);
  EXPECT_NEAR(oneAndHalf.drift / oneAndHalf.halfWidth(), 1.5, 0.1);
  EXPECT_TRUE(oneAndHalf.stationary);
}

TEST(Mser, DeletesADecayAndNothingOfASteadySeries) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise;
  std::vector<double> decay, steady;
  for (int i = 0; i < 200; ++i) {
    const double e = 0.05 * noise(random);
    steady.push_back(1.0 + e);
    decay.push_back(1.0 + 2.0 * std::exp(-i / 10.0) + e);
  }
  const Truncation cut = mserTruncation(decay);
  EXPECT_TRUE(cut.warmupEnded);
  // The transient is below the noise after ln(2 / 0.05) * 10 = 37 blocks.
  EXPECT_GT(cut.deleted, 20);
  EXPECT_LT(cut.deleted, 60);
  EXPECT_LT(mserTruncation(steady).deleted, 10);
  // A series still rising has its best cut at the cap: the warm-up is not over.
  std::vector<double> rising;
  for (int i = 0; i < 100; ++i) rising.push_back(1.0 + 0.01 * i);
  EXPECT_FALSE(mserTruncation(rising).warmupEnded);
}

// A start's interval as batch means make one: t's at batches - 1 degrees of freedom.
Interval interval(double mean, double half, int batches) {
  return Interval{mean, mean - half, mean + half, 0.95, batches - 1.0};
}

TEST(PoolStarts, AgreeingStartsNarrowTheInterval) {
  const std::vector<Interval> starts = {interval(1.00, 0.04, 20), interval(1.02, 0.04, 20)};
  const PooledStarts pooled = poolStarts(starts);
  const Interval& p = pooled.interval;
  EXPECT_FALSE(pooled.disagree);
  EXPECT_NEAR(p.value, 1.01, 1e-12);
  // Two equal standard errors: the pooled one is 1/sqrt(2) of each (t barely changes).
  EXPECT_NEAR(0.5 * (p.high - p.low), 0.04 / std::sqrt(2.0), 0.002);
  EXPECT_LE(p.low, 1.00);
  EXPECT_GE(p.high, 1.02);
}

TEST(PoolStarts, DisjointStartsAreFlaggedAndSpanned) {
  // Two states of one damper (both sweep directions at 11.25 Hz: 5.92 against 4.56 mm).
  const std::vector<Interval> starts = {interval(5.92, 0.15, 20), interval(4.56, 0.12, 20)};
  const PooledStarts p = poolStarts(starts);
  EXPECT_TRUE(p.disagree);
  EXPECT_NEAR(p.interval.low, 4.44, 1e-12);
  EXPECT_NEAR(p.interval.high, 6.07, 1e-12);
}

// Starts 1.00 and 1.15, each +-0.10 at 19 dof: their pooled interval 1.075 +- 0.07 would
// leave both starts' values out; it is widened to hold them. Intervals that touch are not
// disjoint: no second state.
TEST(PoolStarts, TheIntervalHoldsEveryStartsValueAndTouchingIntervalsAgree) {
  const std::vector<Interval> apart = {interval(1.00, 0.10, 20), interval(1.15, 0.10, 20)};
  const PooledStarts p = poolStarts(apart);
  EXPECT_FALSE(p.disagree);
  EXPECT_DOUBLE_EQ(p.interval.low, 1.00);
  EXPECT_DOUBLE_EQ(p.interval.high, 1.15);
  const std::vector<Interval> touching = {interval(1.0, 0.25, 20), interval(1.5, 0.25, 20)};
  EXPECT_FALSE(poolStarts(touching).disagree);
}

// A start without an interval adds no standard error and no degrees of freedom; with none
// among them the pooled dof is 1 (the most conservative t), never 0.
TEST(PoolStarts, WelchDofCountsOnlyStartsWithAnInterval) {
  const std::vector<Interval> one = {interval(2.0, 0.1, 11), pointValue(2.0)};
  const Interval p = poolStarts(one).interval;
  EXPECT_DOUBLE_EQ(p.dof, 10.0);
  // The standard error is the one start's, halved (the mean of two).
  EXPECT_NEAR(p.halfWidth(), 0.05, 1e-12);
}

// An r.m.s. interval as estimateRms makes one: the roots of a symmetric mean-square interval.
Interval rmsOf(double meanSquare, double half, int batches) {
  Interval m = interval(meanSquare, half, batches);
  m.value = std::sqrt(m.value);
  m.low = std::sqrt(std::max(0.0, m.low));
  m.high = std::sqrt(m.high);
  return m;
}

TEST(EstimateRms, OneBlockHasNoInterval) {
  // One period is a value without a spread: no interval, not a zero-width one.
  const std::vector<double> one = {4.0};
  EXPECT_FALSE(estimateRms(one, 0.95, false).hasInterval());
  EXPECT_DOUBLE_EQ(estimateRms(one, 0.95, false).rms.value, 2.0);
  const std::vector<double> two = {4.0, 4.4};
  const Interval e = estimateRms(two, 0.95, false).rms;
  EXPECT_TRUE(e.exists());
  EXPECT_LT(e.low, e.value);
  EXPECT_GT(e.high, e.value);
}

TEST(PoolRmsStarts, PoolsTheMeanSquaresThenTakesTheRoot) {
  // r.m.s. 1.0 [0.63, 1.26] and 1.2 [0.92, 1.45]: asymmetric, as roots are. The pooled value
  // is the root of the mean mean square, sqrt(1.22), not the mean of the roots (1.1).
  const std::vector<Interval> rms = {rmsOf(1.00, 0.6, 20), rmsOf(1.44, 0.6, 20)};
  const std::vector<Interval> squares = {interval(1.00, 0.6, 20), interval(1.44, 0.6, 20)};
  const PooledStarts pooled = poolRmsStarts(rms);
  const Interval& p = pooled.interval;
  const Interval q = poolStarts(squares).interval;
  EXPECT_FALSE(pooled.disagree);
  EXPECT_NEAR(p.value, std::sqrt(1.22), 1e-12);
  EXPECT_NEAR(p.low, std::sqrt(q.low), 1e-12);
  EXPECT_NEAR(p.high, std::sqrt(q.high), 1e-12);
  // Two equal standard errors, 38 Welch degrees of freedom: the mean square's half-width
  // is t_38 / t_19 * 0.6 / sqrt(2).
  const double half = studentTQuantile(0.975, 38) / studentTQuantile(0.975, 19) * 0.6 / std::sqrt(2.0);
  EXPECT_NEAR(p.high * p.high - 1.22, half, 1e-9);
}

TEST(PoolRmsStarts, ALowEndClippedAtZeroIsRestoredFromTheHighEnd) {
  // Mean square 0.01 +- 0.02: the root's low end is 0, not sqrt(-0.01). Pooled alone the
  // start keeps its own interval, which it would not if 0 were squared back.
  const std::vector<Interval> one = {rmsOf(0.01, 0.02, 12)};
  const Interval p = poolRmsStarts(one).interval;
  EXPECT_NEAR(p.value, 0.1, 1e-12);
  EXPECT_EQ(p.low, 0.0);
  EXPECT_NEAR(p.high, std::sqrt(0.03), 1e-12);
}

TEST(EstimateRms, IntervalOfTheRootFollowsFromTheMeanSquare) {
  // Mean squares of a sine of amplitude 2 with a little noise: r.m.s. sqrt(2).
  std::mt19937_64 random(6);
  std::normal_distribution<double> noise;
  std::vector<double> squares;
  for (int i = 0; i < 100; ++i) squares.push_back(2.0 + 0.02 * noise(random));
  const Interval e = estimateRms(squares, 0.95, true).rms;
  EXPECT_NEAR(e.value, std::sqrt(2.0), 0.002);
  EXPECT_LT(e.low, e.value);
  EXPECT_GT(e.high, e.value);
  EXPECT_NEAR(e.relativeHalfWidth(), 0.5 * (e.high - e.low) / e.value, 1e-15);
  // The mean square's half-width h maps to about h / (2 rms^2) relative.
  EXPECT_LT(e.relativeHalfWidth(), 0.002);
}

TEST(Interval, ALabelNamesItsOwnConfidence) {
  EXPECT_EQ(confidenceLabel(0.95), "95%");
  EXPECT_EQ(confidenceLabel(0.99), "99%");
  EXPECT_EQ(confidenceLabel(0.995), "99.5%");
}

TEST(Interval, AValueAloneHasNoIntervalAndAZeroValueNoRelativeWidth) {
  const Interval alone = pointValue(3.0);
  EXPECT_FALSE(alone.exists());
  EXPECT_EQ(alone.low, 3.0);
  EXPECT_EQ(alone.high, 3.0);
  const Interval spread{2.0, 1.5, 2.5, 0.9, 7.0};
  EXPECT_TRUE(spread.exists());
  EXPECT_DOUBLE_EQ(spread.relativeHalfWidth(), 0.25);
  EXPECT_DOUBLE_EQ((Interval{0.0, -1.0, 1.0, 0.95, 3.0}).relativeHalfWidth(), 0.0);
  EXPECT_TRUE(spread.disjointFrom(Interval{3.0, 2.6, 3.4, 0.95, 3.0}));
  EXPECT_FALSE(spread.disjointFrom(Interval{3.0, 2.5, 3.4, 0.95, 3.0}));
}

}  // namespace
}  // namespace granudamp

// engine/steady_state's stopping rule on synthetic signals: a sine, each condition of the
// rule and of the band's, a dying beat, a slow decay deleted as warm-up, a lasting beat, chaos,
// a growing response, a signal at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include "steady_state.hpp"
#include "steady_state_criterion.hpp"

namespace granudamp {
namespace {

using testing::criterion;

constexpr double kFrequency = 10.0;  // Hz, of the synthetic signals
constexpr double kDt = 1.0e-4;       // s

struct Verdict {
  int blocks = 0;        // blocks seen when the rule first held (or the maximum)
  bool converged = false;
  RmsEstimate estimate;  // over the blocks after the warm-up, as a study measures
  std::vector<double> meanSquares;  // every block's
};

// Samples x(t) block by block, as runSteadyState does, until the precision is reached.
// `bandAllowed`: as a run not near resonance (the band may stop it).
Verdict judge(const std::function<double(double)>& x, const SteadyStateSettings& settings,
              int maxBlocks, bool bandAllowed = true) {
  const long blockSteps = std::lround(settings.blockPeriods / kFrequency / kDt);
  Verdict v;
  std::vector<double>& meanSquares = v.meanSquares;
  int nextLook = settings.blocks;
  for (int b = 0; b < maxBlocks && !v.converged; ++b) {
    double sum = 0.0;
    for (long s = 1; s <= blockSteps; ++s) {
      const double value = x(static_cast<double>(b * blockSteps + s) * kDt);
      sum += value * value;
    }
    meanSquares.push_back(sum / static_cast<double>(blockSteps));
    v.blocks = b + 1;
    if (v.blocks < nextLook) continue;
    nextLook = nextLookAt(v.blocks);
    const BlocksJudged judged = judgeBlocks(meanSquares, settings, bandAllowed);
    v.estimate = judged.estimate;
    v.converged = judged.stop;
  }
  return v;
}

const double kOmega = 2.0 * M_PI * kFrequency;

TEST(SteadyState, PureSineStopsAtTheFewestBlocks) {
  const Verdict v = judge([](double t) { return std::sin(kOmega * t); }, criterion(), 100);
  EXPECT_TRUE(v.converged);
  EXPECT_EQ(v.blocks, 10);
  EXPECT_EQ(v.estimate.blocksDeleted, 0);
  EXPECT_NEAR(v.estimate.rms.value, std::sqrt(0.5), 1e-9);
  EXPECT_LT(v.estimate.rms.relativeHalfWidth(), 1e-6);
}

using StoppingRule = bool (*)(const RmsEstimate&, const SteadyStateSettings&);

// An r.m.s. of 1 whose relative half-width is `relative` to the bit (the interval's ends are
// set off the value so that no rounding of 1 +- relative enters).
Interval withRelativeHalfWidth(double relative) {
  return Interval{1.0, -relative, relative, 0.95, 19.0};
}

// The conditions both rules share, each missed in turn from an estimate that meets them all:
// enough kept blocks, no drift beyond the precision, an interval (or band) narrow enough.
void expectSharedConditions(StoppingRule rule, const RmsEstimate& good,
                            const SteadyStateSettings& settings) {
  EXPECT_TRUE(rule(good, settings));
  RmsEstimate e = good;
  e.blocksUsed = settings.blocks - 1;
  EXPECT_FALSE(rule(e, settings)) << "fewer blocks kept than asked";
  e = good;
  e.stationary = false;
  e.relativeDrift = 1.01 * settings.precision;
  EXPECT_FALSE(rule(e, settings)) << "drifting";
  e.relativeDrift = 0.5 * settings.precision;
  EXPECT_TRUE(rule(e, settings)) << "a drift below the precision is no reason";
  e = good;
  e.rms = withRelativeHalfWidth(1.01 * settings.precision);
  EXPECT_FALSE(rule(e, settings)) << "interval too wide";
}

// Every condition of the stopping rule is needed: an estimate that meets all of them stops,
// and one that misses any single one (fewer kept blocks than asked after the warm-up's
// deletion, a warm-up not over, correlated batches, a drift beyond the precision, an interval
// too wide) does not.
TEST(SteadyState, StoppingRuleNeedsEveryCondition) {
  const SteadyStateSettings settings = criterion();
  RmsEstimate good;
  good.warmupEnded = true;
  good.independentBatches = true;
  good.stationary = true;
  good.blocksUsed = settings.blocks;
  good.rms = withRelativeHalfWidth(settings.precision);
  expectSharedConditions(precisionReached, good, settings);
  RmsEstimate e = good;
  e.warmupEnded = false;
  EXPECT_FALSE(precisionReached(e, settings)) << "warm-up not over";
  e = good;
  e.independentBatches = false;
  EXPECT_FALSE(precisionReached(e, settings)) << "correlated batches";
}

// The band rule likewise: a band that meets every condition stops, one that misses any does
// not, and a batch-means estimate is never taken for a band.
TEST(SteadyState, BandRuleNeedsEveryCondition) {
  const SteadyStateSettings settings = criterion();
  RmsEstimate good;
  good.band = true;
  good.stationary = true;
  good.blocksUsed = settings.blocks;
  good.rms = withRelativeHalfWidth(settings.precision);
  expectSharedConditions(bandReached, good, settings);
  RmsEstimate e = good;
  e.band = false;
  EXPECT_FALSE(bandReached(e, settings)) << "batch means, not a band";
}

// The band spans the kept blocks' r.m.s., the warm-up left out, around the same estimate.
TEST(SteadyState, BandIsTheHullOfTheKeptBlocks) {
  const std::vector<double> meanSquares = {9.0, 0.25, 1.0, 1.21, 0.81, 1.0};
  RmsEstimate e;
  e.rms.value = 1.0;
  e.blocksDeleted = 2;
  e.blocksUsed = 4;
  const RmsEstimate band = bandEstimate(meanSquares, e);
  EXPECT_TRUE(band.band);
  EXPECT_DOUBLE_EQ(band.rms.low, 0.9);
  EXPECT_DOUBLE_EQ(band.rms.high, 1.1);
  EXPECT_DOUBLE_EQ(band.rms.relativeHalfWidth(), 0.1);
  EXPECT_EQ(band.rms.value, 1.0);
  EXPECT_EQ(band.blocksUsed, 4);
}

// A beat of 1% dying over 3 s (the free vibration a rigid start leaves, 1.45 Hz from the
// drive): its blocks swing in step, so batch means find them correlated and MSER no end to
// the warm-up for many seconds, though every block lies within 1.5% of the steady r.m.s.
// The band stops it at the first look, and holds the steady r.m.s.
TEST(SteadyState, DyingBeatStopsOnItsBand) {
  const auto x = [](double t) {
    return std::sin(kOmega * t) +
           0.01 * std::exp(-t / 3.0) * std::sin(2.0 * M_PI * (kFrequency - 1.45) * t);
  };
  SteadyStateSettings settings = criterion();
  settings.precision = 0.07;
  const Verdict v = judge(x, settings, 300);
  ASSERT_TRUE(v.converged);
  EXPECT_TRUE(v.estimate.band);
  EXPECT_LE(v.blocks, 15);  // within the first looks (10, 11, 13, 15)
  EXPECT_FALSE(precisionReached(estimateRms(v.meanSquares, settings.confidence, true), settings))
      << "batch means alone would go on";
  const double exact = std::sqrt(0.5);
  EXPECT_LE(v.estimate.rms.low, exact);
  EXPECT_GE(v.estimate.rms.high, exact);
  EXPECT_LT(v.estimate.rms.relativeHalfWidth(), 0.015);
}

TEST(SteadyState, SlowDecayIsDeletedAsWarmUp) {
  // A transient with a 2 s decay time on a response whose amplitude scatters by 3% from
  // period to period (as a bed's does): MSER-5 cuts the transient off and the kept blocks'
  // interval holds the steady r.m.s. (seeds 1 to 8 all stop within 70 blocks, covered).
  std::mt19937_64 random(1);
  std::normal_distribution<double> noise;
  std::vector<double> amplitude(3000);
  double meanSquare = 0.0;
  for (double& a : amplitude) {
    a = 1.0 + 0.03 * noise(random);
    meanSquare += 0.5 * a * a / static_cast<double>(amplitude.size());
  }
  const double exact = std::sqrt(meanSquare);
  const double tau = 2.0;
  const auto x = [&](double t) {
    const auto period = static_cast<std::size_t>(t * kFrequency);
    return amplitude[period] * std::sin(kOmega * t) +
           0.5 * std::exp(-t / tau) * std::sin(2.37 * kOmega * t);
  };
  const SteadyStateSettings settings = criterion();
  const Verdict v = judge(x, settings, 2000);
  ASSERT_TRUE(v.converged);
  EXPECT_GE(v.estimate.blocksDeleted, 10);  // a second of transient
  EXPECT_LE(v.estimate.rms.low, exact);
  EXPECT_GE(v.estimate.rms.high, exact);
  // Kept, the first blocks would put the estimate off by more than the precision.
  const double all = std::sqrt(std::accumulate(v.meanSquares.begin(), v.meanSquares.end(), 0.0) /
                               static_cast<double>(v.meanSquares.size()));
  EXPECT_GT(all / exact - 1.0, settings.precision);
}

TEST(SteadyState, LastingBeatIsAveragedOverWholeBeats) {
  // Two tones 0.7 Hz apart: the block r.m.s. swings with the 1.4 s beat, 14 blocks long,
  // so neighbouring blocks are correlated; the batches grow past the beat and the interval
  // holds the r.m.s. of the two tones, sqrt((1 + 0.09) / 2). Batches of 4 blocks swing
  // against each other (r1 < 0), so the interval is wider than the error: 1.2% after 3000.
  const auto x = [](double t) {
    return std::sin(kOmega * t) + 0.3 * std::sin(2.0 * M_PI * (kFrequency + 0.7) * t);
  };
  SteadyStateSettings settings = criterion();
  settings.precision = 0.05;
  const Verdict v = judge(x, settings, 3000);
  ASSERT_TRUE(v.converged);
  EXPECT_GT(v.estimate.batchSize, 1);
  EXPECT_GT(v.blocks, 28);  // at least two beats
  const double exact = std::sqrt(1.09 / 2.0);
  EXPECT_LE(v.estimate.rms.low, exact);
  EXPECT_GE(v.estimate.rms.high, exact);
}

TEST(SteadyState, ChaoticAmplitudeGetsAnIntervalThatHoldsItsMean) {
  // Each period's amplitude from the logistic map at r = 3.9 (chaotic; r = 4 can round
  // onto 0 in floating point and stay there): a stationary but aperiodic response. Its
  // long-run r.m.s. comes from 200,000 periods of the map.
  std::vector<double> amplitude{0.3};
  for (int n = 0; n < 200000; ++n) {
    const double a = amplitude.back();
    amplitude.push_back(3.9 * a * (1.0 - a));
  }
  double meanSquare = 0.0;
  for (const double a : amplitude) meanSquare += 0.5 * (0.5 + a) * (0.5 + a);
  const double exact = std::sqrt(meanSquare / static_cast<double>(amplitude.size()));
  const auto x = [&amplitude](double t) {
    const auto period = static_cast<std::size_t>(t * kFrequency);
    return (0.5 + amplitude[period]) * std::sin(kOmega * t);
  };
  SteadyStateSettings settings = criterion();
  settings.precision = 0.02;
  const Verdict v = judge(x, settings, 5000);
  ASSERT_TRUE(v.converged);
  EXPECT_GT(v.blocks, 40);  // a chaotic response needs many periods, unlike a sine
  EXPECT_LE(v.estimate.rms.low, exact);
  EXPECT_GE(v.estimate.rms.high, exact);
}

TEST(SteadyState, GrowingResponseNeverStops) {
  // A response still growing (a transient longer than the run): MSER finds no end to it.
  const auto x = [](double t) { return (1.0 + t) * std::sin(kOmega * t); };
  EXPECT_FALSE(judge(x, criterion(), 300).converged);
}

TEST(SteadyState, AtRestIsSteady) {
  const Verdict v = judge([](double) { return 0.0; }, criterion(), 100);
  EXPECT_TRUE(v.converged);
  EXPECT_EQ(v.estimate.rms.value, 0.0);
}

}  // namespace
}  // namespace granudamp

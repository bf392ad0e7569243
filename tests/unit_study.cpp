// The pieces of a study alone: the steady-state criterion on synthetic signals, the peak
// search on a response with a known maximum, and the engine's steady-state run.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include "bench_ladders.hpp"
#include "output_analysis.hpp"
#include "peak_search.hpp"
#include "point_outcome.hpp"
#include "scene_builders.hpp"
#include "steady_state.hpp"
#include "study_plan.hpp"

namespace granudamp {
namespace {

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

SteadyStateSettings criterion() {
  SteadyStateSettings s;
  s.blockPeriods = 1;
  s.blocks = 10;
  s.precision = 0.01;
  return s;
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

// The engine: a damper without particles starts on the closed-form steady state of eq. (1)
// and so is periodic from its first blocks, at the closed-form amplitude.
TEST(SteadyStateRun, BarePrimaryStartsOnItsSteadyState) {
  for (const double f : {9.0, 11.5, 11.77, 14.0}) {
    Scene scene = testing::table1Scene(0);
    scene.excitation.frequency = f;
    SteadyStateSettings settings = criterion();
    settings.precision = 1e-4;
    const SteadyRun run = runSteadyState(scene, settings);
    const PrimarySystem& p = scene.primary;
    const double w = 2.0 * M_PI * f;
    const double amplitude = scene.excitation.amplitude *
                             std::abs(std::complex<double>(p.stiffness, p.damping * w) /
                                      std::complex<double>(p.stiffness - p.mass * w * w,
                                                           p.damping * w));
    EXPECT_TRUE(run.converged) << f;
    // The integrator's steady state differs from the closed form in the last digits: near
    // resonance MSER sees that tiny transient decay (35 blocks at 11.77 Hz), elsewhere it
    // stops at 10 or 15 blocks.
    EXPECT_LE(run.blockRms.size(), 40u) << f;
    EXPECT_LT(run.run.rmsInterval.rms.relativeHalfWidth(), 1e-4) << f;
    EXPECT_NEAR(run.run.rmsDisplacement / (amplitude / std::sqrt(2.0)), 1.0, 1e-4) << f;
    EXPECT_LT(run.run.balance.relativeError, 1e-6) << f;
  }
}

// Below resonance the bed moves with the cavity: started on the rigid system's closed-form
// steady state (primary plus bed mass) the response is steady from its first blocks; started
// from rest it carries the primary's free vibration, which decays over 2M/c = 5 s.
Scene rigidScene() {
  Scene scene = testing::table1Scene(60);
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.2;
  scene.excitation.frequency = 9.0;
  return scene;
}

SteadyStateSettings rigidSettings() {
  SteadyStateSettings settings;
  settings.blocks = 10;
  settings.precision = 0.01;
  settings.maxTime = 4.0;
  return settings;
}

TEST(SteadyStateRun, RigidStartCutsTheTransient) {
  const Scene scene = rigidScene();
  ASSERT_TRUE(startsOnRigidSteadyState(scene));
  const SteadyRun rigid = runSteadyState(scene, rigidSettings());
  SteadyStateSettings fromRest = rigidSettings();
  fromRest.rigidStart = false;
  const SteadyRun rest = runSteadyState(scene, fromRest);
  EXPECT_TRUE(rigid.rigidStart);
  EXPECT_FALSE(rest.rigidStart);
  // From rest the free vibration is still there after 4 s; on the rigid steady state the
  // run is precise to 1% after 3.3 s, a 1.1 s transient deleted (the bed is not quite rigid:
  // it slides and rearranges as the cavity starts to move).
  ASSERT_TRUE(rigid.converged);
  EXPECT_FALSE(rest.converged);
  EXPECT_LT(rigid.warmupTime, 1.5);
  EXPECT_LT(rigid.excitedTime, rest.excitedTime);
  // Both measure the same steady state.
  EXPECT_LE(rest.run.rmsInterval.rms.low, rigid.run.rmsInterval.rms.high);
  EXPECT_GE(rest.run.rmsInterval.rms.high, rigid.run.rmsInterval.rms.low);
  EXPECT_LT(rigid.run.balance.relativeError, 1e-3);
  EXPECT_EQ(rigid.run.particlesOutside, 0);
}

// A base drive that does not start on the rigid steady state (near resonance; here from
// rest, with a damper heavy enough for the run to settle at once) is first judged once it has
// run its resonance time, and never on its band; a rigid start is held back by nothing.
TEST(SteadyStateRun, NearResonanceAStartRunsItsResonanceTime) {
  Scene scene = rigidScene();
  scene.primary.damping = 5.0;  // 2M/c = 0.12 s
  SteadyStateSettings settings = rigidSettings();
  settings.precision = 0.5;  // any interval will do
  settings.maxTime = 6.0;
  settings.rigidStart = false;
  const SteadyRun free = runSteadyState(scene, settings);
  ASSERT_TRUE(free.converged);
  settings.resonanceTime = free.excitedTime + 0.5;
  const SteadyRun held = runSteadyState(scene, settings);
  ASSERT_TRUE(held.converged);
  EXPECT_GE(held.excitedTime, settings.resonanceTime);
  EXPECT_FALSE(held.run.rmsInterval.band);
  settings.rigidStart = true;
  const SteadyRun rigid = runSteadyState(scene, settings);
  EXPECT_TRUE(rigid.rigidStart);
  EXPECT_LT(rigid.excitedTime, settings.resonanceTime);
}

TEST(SteadyStateRun, ContinuingFromASteadyStateNeedsNoSettling) {
  const Scene scene = rigidScene();
  const SteadyRun fresh = runSteadyState(scene, rigidSettings());
  ASSERT_TRUE(fresh.converged);
  const ContinuationState handed =
      ContinuationState::fromBytes(fresh.end.toBytes());  // through the file format
  const SteadyRun continued = runSteadyState(scene, rigidSettings(), &handed);
  EXPECT_TRUE(continued.converged);
  EXPECT_EQ(continued.run.settleSteps, 0);
  EXPECT_LE(continued.run.rmsInterval.rms.low, fresh.run.rmsInterval.rms.high);
  EXPECT_GE(continued.run.rmsInterval.rms.high, fresh.run.rmsInterval.rms.low);
  EXPECT_EQ(continued.run.particlesOutside, 0);
  EXPECT_LT(continued.run.balance.relativeError, 1e-3);
}

// A chain's next point starts its primary on the rigid steady state at its own frequency; the
// particles keep their velocities relative to the cavity: v - V_end + V_start. The kinetic
// energy the run starts with says so (its shadow term, -dt^2 |F|^2 / 8m, is 6e-6 of it here).
TEST(SteadyStateRun, ContinuedBedKeepsItsVelocityRelativeToTheCavity) {
  const Scene first = rigidScene();
  SteadyStateSettings brief = rigidSettings();
  brief.maxTime = 0.5;
  const SteadyRun before = runSteadyState(first, brief);
  Scene next = first;
  next.excitation.frequency = 8.0;
  ASSERT_TRUE(startsOnRigidSteadyState(next));
  const double startVelocity = rigidSteadyStateStart(next).second;
  ASSERT_GT(std::abs(startVelocity - before.end.cavityVelocity), 0.01);  // a real shift
  const SteadyRun after = runSteadyState(next, brief, &before.end);
  const double mass = sphereMass(first.species[0]);
  double expected = 0.0;
  const std::vector<double>& v = before.end.velocity;
  for (std::size_t i = 0; i < v.size(); i += 3) {
    const double vx = v[i] - before.end.cavityVelocity + startVelocity;
    expected += 0.5 * mass * (vx * vx + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]);
  }
  EXPECT_NEAR(after.run.initialEnergy.translational / expected, 1.0, 1e-4);
}

TEST(SteadyStateRun, PrescribedCavityContinuesToo) {
  // The cavity's motion is given: a continued point starts it at X = 0 again, where the
  // chain's previous point ended (whole periods), with the particles as they were.
  Scene scene = testing::table1Scene(40);
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.2;
  SteadyStateSettings settings;
  settings.blocks = 10;
  settings.maxTime = 2.0;
  const SteadyRun first = runSteadyState(scene, settings);
  scene.excitation.frequency = 11.5;
  const SteadyRun next = runSteadyState(scene, settings, &first.end);
  EXPECT_EQ(next.run.settleSteps, 0);
  // The prescribed cavity's r.m.s. is a / sqrt(2), whatever the particles do.
  EXPECT_NEAR(next.run.rmsDisplacement / (scene.excitation.amplitude / std::sqrt(2.0)), 1.0, 1e-3);
  EXPECT_EQ(next.run.particlesOutside, 0);
  EXPECT_LT(next.run.balance.relativeError, 1e-3);
}

PointOutcome start(double rms, double relative, bool converged) {
  PointOutcome o;
  o.rms = Interval{rms, rms * (1.0 - relative), rms * (1.0 + relative), 0.95, 19.0};
  o.batches = 20;
  o.blocksUsed = 40;
  o.converged = converged;
  o.excitedTime = 2.0;
  o.wallSeconds = 3.0;
  return o;
}

TEST(PooledOutcome, TwoPreciseStartsThatDisagreeAreMultistable) {
  // Both sweep directions at 11.25 Hz: 5.92 against 4.56 mm, each +-3%.
  const PointOutcome p = pooledOutcome({start(5.92e-3, 0.03, true), start(4.56e-3, 0.03, true)});
  EXPECT_TRUE(p.multistable);
  EXPECT_EQ(p.starts, 2);
  EXPECT_NEAR(p.rms.low, 4.56e-3 * 0.97, 1e-15);  // the interval spans both starts'
  EXPECT_NEAR(p.rms.high, 5.92e-3 * 1.03, 1e-15);
  EXPECT_EQ(p.excitedTime, 4.0);
  EXPECT_EQ(p.wallSeconds, 6.0);
  ASSERT_EQ(p.startResults.size(), 2u);
  EXPECT_EQ(p.startResults[1].rms.value, 4.56e-3);
  // Still in their transient, they may disagree for that alone: spanned, not flagged.
  const PointOutcome young =
      pooledOutcome({start(5.92e-3, 0.03, false), start(4.56e-3, 0.03, true)});
  EXPECT_FALSE(young.multistable);
  EXPECT_FALSE(young.converged);
  EXPECT_NEAR(young.rms.high, 5.92e-3 * 1.03, 1e-15);
  // Agreeing starts: one estimate, a narrower interval than either.
  const PointOutcome agree =
      pooledOutcome({start(5.00e-3, 0.04, true), start(5.10e-3, 0.04, true)});
  EXPECT_FALSE(agree.multistable);
  // The root of the mean of the mean squares, not the mean of the roots (5.05e-3).
  EXPECT_NEAR(agree.rms.value, std::sqrt(0.5 * (5.00e-3 * 5.00e-3 + 5.10e-3 * 5.10e-3)), 1e-15);
  EXPECT_LT(agree.rms.relativeHalfWidth(), 0.04);
  EXPECT_TRUE(agree.converged);
}

TEST(ContinuationState, BytesRoundTripExactlyAndRejectDamage) {
  ContinuationState s;
  s.position = {1.0, 2.0, 3.0};
  s.velocity = {-1.5, 0.25, 1e-300};
  s.angularVelocity = {7.0, 8.0, 9.0};
  s.cavityPosition = 1.0 / 3.0;
  s.cavityVelocity = -2.0 / 7.0;
  std::vector<unsigned char> bytes = s.toBytes();
  const ContinuationState back = ContinuationState::fromBytes(bytes);
  EXPECT_EQ(back.position, s.position);
  EXPECT_EQ(back.velocity, s.velocity);
  EXPECT_EQ(back.angularVelocity, s.angularVelocity);
  EXPECT_EQ(back.cavityPosition, s.cavityPosition);
  EXPECT_EQ(back.cavityVelocity, s.cavityVelocity);
  bytes.pop_back();
  EXPECT_THROW(ContinuationState::fromBytes(bytes), std::invalid_argument);
  EXPECT_THROW(ContinuationState::fromBytes(std::vector<unsigned char>(40, 0)),
               std::invalid_argument);
}

// |X / a| of a damped oscillator, resonance at 11.13 Hz with zeta = 0.02 (half-width
// 0.22 Hz, narrow against the 0.5 Hz coarse grid): its maximum is at fn sqrt(1 - 2 zeta^2)
// with value 1 / (2 zeta sqrt(1 - zeta^2)).
constexpr double kNatural = 11.13, kZeta = 0.02;
double resonance(double f) {
  const double fn = kNatural, zeta = kZeta, r = f / fn;
  return 1.0 / std::sqrt((1.0 - r * r) * (1.0 - r * r) + (2.0 * zeta * r) * (2.0 * zeta * r));
}
// The resonance measured to within +-`relative` (a zero-width interval when 0).
std::function<Interval(double)> measured(double relative) {
  return [relative](double f) {
    const double v = resonance(f);
    return Interval{v, v * (1.0 - relative), v * (1.0 + relative)};
  };
}

TEST(PeakSearch, RefinesToTheTrueMaximum) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const double peak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - kZeta * kZeta));
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  int calls = 0;
  const PeakSearchResult r = findPeak(coarse, 0.01, [&calls](double f) {
    ++calls;
    return measured(0.0)(f);
  });
  EXPECT_TRUE(r.bracketed);
  EXPECT_NEAR(r.frequency / fPeak, 1.0, 0.01);
  EXPECT_NEAR(r.value.value / peak, 1.0, 0.001);
  EXPECT_EQ(r.evaluations, calls);
  // The coarse grid alone is over 10% off in value here: the refinement makes it right.
  EXPECT_GT(std::abs(resonance(11.0) / peak - 1.0), 0.1);
  EXPECT_LE(calls, static_cast<int>(coarse.size()) + refinementEvaluations(1.0, 0.01) + 1);
}

TEST(PeakSearch, SweepOrderDoesNotChangeThePeak) {
  const std::vector<double> up = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0};
  const std::vector<double> down(up.rbegin(), up.rend());
  const PeakSearchResult a = findPeak(up, 0.02, measured(0.0));
  const PeakSearchResult b = findPeak(down, 0.02, measured(0.0));
  EXPECT_EQ(a.frequency, b.frequency);
  EXPECT_EQ(a.value.value, b.value.value);
}

// A window around a good guess, spaced half the coarse step, finds the true maximum with
// 4 fewer coarse points and a bracket half as wide to refine.
TEST(PeakSearch, WindowAroundTheExpectedPeakFindsItWithFewerPoints) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const double peak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - kZeta * kZeta));
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  const PeakSearchResult whole = findPeak(coarse, 0.01, measured(0.0));
  std::vector<double> asked;
  const PeakSearchResult window = findPeak(coarse, 0.01, [&asked](double f) {
    asked.push_back(f);
    return measured(0.0)(f);
  }, 11.1);
  EXPECT_EQ(std::vector<double>(asked.begin(), asked.begin() + 3),
            (std::vector<double>{10.85, 11.1, 11.35}));
  EXPECT_TRUE(window.bracketed);
  EXPECT_EQ(window.coarseEvaluations, 3);
  EXPECT_EQ(window.evaluations, static_cast<int>(asked.size()));
  EXPECT_LE(window.bracketHigh - window.bracketLow, 0.01);
  EXPECT_NEAR(window.frequency / fPeak, 1.0, 0.01);
  EXPECT_NEAR(window.value.value / peak, 1.0, 0.001);
  EXPECT_EQ(whole.coarseEvaluations, 7);
  EXPECT_LE(window.evaluations, whole.evaluations - 5);
}

// A wrong guess costs a point a spacing: the window widens towards the larger values until
// its maximum is inside; at the range's end it stops, unbracketed like the whole pass.
TEST(PeakSearch, WindowAroundAWrongGuessWidensUntilThePeakIsInside) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  std::vector<double> asked;
  const PeakSearchResult window = findPeak(coarse, 0.01, [&asked](double f) {
    asked.push_back(f);
    return measured(0.0)(f);
  }, 12.4);  // kept a spacing inside the range: 12.25
  // 11.0 lies 0.1255 Hz below the peak, 11.25 0.1245 above, but the low side falls slower.
  ASSERT_GE(asked.size(), 8u);
  EXPECT_EQ(std::vector<double>(asked.begin(), asked.begin() + 8),
            (std::vector<double>{12.0, 12.25, 12.5, 11.75, 11.5, 11.25, 11.0, 10.75}));
  EXPECT_EQ(window.coarseEvaluations, 8);
  EXPECT_TRUE(window.bracketed);
  EXPECT_NEAR(window.frequency / fPeak, 1.0, 0.01);
  const std::vector<double> low = {8.0, 8.5, 9.0, 9.5};
  const PeakSearchResult end = findPeak(low, 0.02, measured(0.0), 8.0);
  EXPECT_FALSE(end.bracketed);
  EXPECT_EQ(end.frequency, 9.5);
  EXPECT_EQ(end.evaluations, 7);  // 8.0 to 9.5 by 0.25
}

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

// At the high end (a band below the resonance) and at the low end (a band above it, falling
// from its first point): the maximum is the end point, unbracketed, found with the coarse pass.
TEST(PeakSearch, MaximumAtTheEndOfTheRangeIsReportedUnbracketed) {
  const auto expectEnd = [](const std::vector<double>& coarse, double peak, double low,
                            double high) {
    const PeakSearchResult r = findPeak(coarse, 0.02, measured(0.0));
    EXPECT_FALSE(r.bracketed) << peak;
    EXPECT_EQ(r.frequency, peak);
    EXPECT_EQ(r.evaluations, 4) << peak;
    EXPECT_EQ(r.bracketLow, low) << peak;
    EXPECT_EQ(r.bracketHigh, high) << peak;
  };
  expectEnd({8.0, 8.5, 9.0, 9.5}, 9.5, 9.0, 9.5);
  expectEnd({13.0, 13.5, 14.0, 14.5}, 13.0, 13.0, 13.5);
}

TEST(PeakSearch, SharpPeakWithNarrowIntervalsKeepsTheBracket) {
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  const PeakSearchResult r = findPeak(coarse, 0.01, measured(1e-6));
  EXPECT_EQ(r.candidates, 1);
  EXPECT_LE(r.bracketHigh - r.bracketLow, 0.01);
  EXPECT_LE(r.value.low, r.value.value);
  EXPECT_GE(r.value.high, r.value.value);
  EXPECT_NEAR(r.value.high / r.value.value, 1.0 + 1e-6, 1e-12);
}

// At +-5% the points within 5% of the maximum cannot be told from it: the frequency
// interval holds every one of them and the value interval their largest ends.
TEST(PeakSearch, NoisyMaximumWidensTheFrequencyIntervalToEveryCandidate) {
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  std::vector<std::pair<double, Interval>> seen;
  const auto response = [&seen](double f) {
    seen.emplace_back(f, measured(0.05)(f));
    return seen.back().second;
  };
  const PeakSearchResult r = findPeak(coarse, 0.01, response);
  const Interval best = measured(0.05)(r.frequency);
  double low = r.frequency, high = r.frequency, valueHigh = 0.0;
  int candidates = 0;
  for (const auto& [f, e] : seen) {
    valueHigh = std::max(valueHigh, e.high);
    if (e.high <= best.low) continue;
    ++candidates;
    low = std::min(low, f);
    high = std::max(high, f);
  }
  EXPECT_GT(candidates, 1);
  EXPECT_EQ(r.candidates, candidates);
  EXPECT_EQ(r.bracketLow, low);
  EXPECT_EQ(r.bracketHigh, high);
  EXPECT_GT(r.bracketHigh - r.bracketLow, 0.05);  // wider than the 0.01 Hz tolerance
  EXPECT_EQ(r.value.high, valueHigh);
  EXPECT_EQ(r.value.low, best.low);  // the best point has the largest low end
}

// A response read from a table of frequencies, `otherwise` elsewhere.
std::function<Interval(double)> tabled(std::vector<std::pair<double, Interval>> table,
                                            Interval otherwise) {
  return [table = std::move(table), otherwise](double f) {
    for (const auto& [at, value] : table) {
      if (at == f) return value;
    }
    return otherwise;
  };
}

// Hand-made values on a coarse grid of 4 with a tolerance wider than the grid (no
// refinement), so every number is known: 11 Hz is the best estimate, but 12 Hz has the larger
// low end (a narrower interval), so valueLow is 12 Hz's and 10 Hz, whose high end is below
// it, cannot be the maximum, although it reaches above 11 Hz's own low end.
TEST(PeakSearch, CandidatesAreJudgedAgainstTheLargestLowEnd) {
  const std::vector<double> coarse = {9.0, 10.0, 11.0, 12.0};
  const PeakSearchResult r = findPeak(coarse, 5.0,
                                      tabled({{10.0, {4.5, 3.0, 5.5}},
                                              {11.0, {6.0, 4.0, 8.0}},
                                              {12.0, {5.9, 5.7, 6.1}}},
                                             {1.0, 0.9, 1.1}));
  EXPECT_TRUE(r.bracketed);
  EXPECT_EQ(r.evaluations, 4);
  EXPECT_EQ(r.frequency, 11.0);
  EXPECT_EQ(r.value.value, 6.0);
  EXPECT_EQ(r.value.low, 5.7);
  EXPECT_EQ(r.value.high, 8.0);
  EXPECT_EQ(r.candidates, 2);  // 11 and 12 Hz
  EXPECT_EQ(r.bracketLow, 10.0);  // the bracket itself, [f(i-1), f(i+1)]
  EXPECT_EQ(r.bracketHigh, 12.0);
  EXPECT_FALSE(r.widened);
}

// An unbracketed noisy maximum: the coarse maximum at the upper end, a point two steps
// below reaching it, so the interval is widened beyond the end's neighbours.
TEST(PeakSearch, UnbracketedNoisyMaximumIsWidened) {
  const std::vector<double> coarse = {9.0, 10.0, 11.0, 12.0};
  const PeakSearchResult r = findPeak(
      coarse, 0.01,
      tabled({{12.0, {6.0, 5.0, 7.0}}, {10.0, {5.5, 4.5, 6.5}}}, {2.0, 1.8, 2.2}));
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.evaluations, 4);
  EXPECT_EQ(r.frequency, 12.0);
  EXPECT_EQ(r.candidates, 2);
  EXPECT_EQ(r.bracketLow, 10.0);
  EXPECT_EQ(r.bracketHigh, 12.0);
  EXPECT_TRUE(r.widened);
}

TEST(PeakSearch, OnePointAndNoPoints) {
  const std::vector<double> one = {11.0};
  const PeakSearchResult r = findPeak(one, 0.01, measured(0.05));
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.frequency, 11.0);
  EXPECT_EQ(r.candidates, 1);
  EXPECT_EQ(r.bracketLow, 11.0);
  EXPECT_EQ(r.bracketHigh, 11.0);
  const PeakSearchResult none = findPeak({}, 0.01, measured(0.05));
  EXPECT_EQ(none.evaluations, 0);
}

// A bracket already as narrow as the tolerance is not refined: the coarse points are all
// the search evaluates, and the bracket is [f(i-1), f(i+1)].
TEST(PeakSearch, BracketWithinTheToleranceIsNotRefined) {
  const std::vector<double> coarse = {10.5, 11.0, 11.5};
  EXPECT_EQ(refinementEvaluations(1.0, 1.0), 0);
  EXPECT_GT(refinementEvaluations(1.0, 0.99), 0);
  const PeakSearchResult r = findPeak(coarse, 1.0, measured(0.0));
  EXPECT_TRUE(r.bracketed);
  EXPECT_EQ(r.evaluations, 3);
  EXPECT_EQ(r.frequency, 11.0);
  EXPECT_EQ(r.bracketLow, 10.5);
  EXPECT_EQ(r.bracketHigh, 11.5);
  // A hair tighter, and it refines.
  EXPECT_GT(findPeak(coarse, 0.99, measured(0.0)).evaluations, 3);
}

// Two points: the larger is at an end whichever it is, so the peak is not bracketed; the
// interval is the grid, and nothing is refined.
TEST(PeakSearch, TwoPointGridIsNeverBracketed) {
  for (const std::vector<double>& coarse :
       {std::vector<double>{10.0, 11.0}, std::vector<double>{11.0, 12.0}}) {
    const PeakSearchResult r = findPeak(coarse, 0.01, measured(0.0));
    EXPECT_FALSE(r.bracketed);
    EXPECT_EQ(r.evaluations, 2);
    EXPECT_EQ(r.frequency, 11.0);  // the one nearer the resonance, at 11.13 Hz
    EXPECT_EQ(r.bracketLow, coarse[0]);
    EXPECT_EQ(r.bracketHigh, coarse[1]);
  }
}

// Two equal maxima a grid step apart (a flat top): both are candidates, whichever the
// search settles on, and the frequency interval spans both.
TEST(PeakSearch, TiedCoarseMaximaAreBothCandidates) {
  const std::vector<double> coarse = {10.0, 10.5, 11.0, 11.5, 12.0};
  const auto flatTop = [](double f) {
    const double v = f >= 10.5 && f <= 11.0 ? 2.0 : 1.0;
    return Interval{v, v - 0.1, v + 0.1};
  };
  const PeakSearchResult r = findPeak(coarse, 0.01, flatTop);
  EXPECT_EQ(r.value.value, 2.0);
  EXPECT_LE(r.bracketLow, 10.5);
  EXPECT_GE(r.bracketHigh, 11.0);
  EXPECT_GE(r.candidates, 2);
  EXPECT_EQ(r.value.low, 1.9);
  EXPECT_EQ(r.value.high, 2.1);
}

}  // namespace
}  // namespace granudamp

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

// The study file is checked by the case loader's validator: a misspelled key gets the
// nearest known key, at the top level and inside a section.
std::string studyProblems(const nlohmann::json& study) {
  try {
    resolveStudy(study, "study.json", ".", {});
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json smallStudy() {
  return {{"kind", "frequency_response"},
          {"base", nlohmann::json::object()},
          {"x", {{"key", "excitation.frequency"}, {"values", {10.0, 11.0}}}}};
}

TEST(StudyFile, MisspelledKeyGetsTheNearestKey) {
  nlohmann::json study = smallStudy();
  study["stedy_state"] = {{"tolerance", 0.1}};
  EXPECT_EQ(studyProblems(study),
            "study.json: /stedy_state: unknown key; did you mean 'steady_state'?");
  study = smallStudy();
  study["continuation"] = {{"enabeld", false}};
  EXPECT_EQ(studyProblems(study),
            "study.json: /continuation/enabeld: unknown key; did you mean "
            "'continuation.enabled'?");
}

TEST(StudyFile, UnknownKeyFarFromAnyListsTheKnownOnes) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"convergence_window", 3}};
  EXPECT_EQ(studyProblems(study),
            "study.json: /steady_state/convergence_window: unknown key; steady_state has "
            "block_periods, blocks, precision, confidence, starts, rigid_start, resonance_time, "
            "max_time");
}

TEST(StudyFile, StudyKeysKeepTheirOwnRules) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"blocks", 20.0}};  // an integer written as one
  study["fidelity"] = "fast";
  EXPECT_EQ(studyProblems(study),
            "study.json: /fidelity: must be \"preview\" or \"paper\", got \"fast\"\n"
            "study.json: /steady_state/blocks: must be an integer from 10 to 100000, got 20.0");
}

TEST(StudyFile, IntervalKeysAreCheckedAndTheOldCriterionIsNamed) {
  const auto problem = [](const char* key, nlohmann::json value) {
    nlohmann::json study = smallStudy();
    study["steady_state"] = {{key, value}};
    return studyProblems(study);
  };
  const struct {
    const char* key;
    double value;
    const char* rule;  // empty: accepted
  } cases[] = {
      {"precision", 0.0, "must be a number above 0 and at most 0.5, got 0.0"},
      {"precision", 0.6, "must be a number above 0 and at most 0.5, got 0.6"},
      {"precision", 0.5, ""},
      {"confidence", 1.0, "must be a number above 0.5 and below 1, got 1.0"},
      {"confidence", 0.5, "must be a number above 0.5 and below 1, got 0.5"},
  };
  for (const auto& c : cases) {
    const std::string expected =
        *c.rule ? "study.json: /steady_state/" + std::string(c.key) + ": " + c.rule : "";
    EXPECT_EQ(problem(c.key, c.value), expected) << c.key << " " << c.value;
  }
  EXPECT_EQ(problem("starts", 0),
            "study.json: /steady_state/starts: must be an integer from 1 to 64, got 0");
  EXPECT_EQ(problem("tolerance", 0.01),
            "study.json: /steady_state/tolerance: no longer a key: a point now stops when its "
            "confidence interval is narrow enough; set steady_state.precision (relative "
            "half-width, e.g. 0.03) instead");
}

// Each steady_state key lands in its own setting and is written back under its own name:
// the one table (study_schema.hpp) wires all of them, so a crossed pair would show here.
TEST(StudyFile, EverySteadyStateKeyIsReadIntoItsSettingAndWrittenBack) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"block_periods", 3}, {"blocks", 17},         {"precision", 0.04},
                           {"confidence", 0.9},  {"starts", 5},          {"rigid_start", false},
                           {"resonance_time", 7.5}, {"max_time", 12.5}};
  const StudyPlan plan = resolveStudy(study, "study.json", ".", {});
  const SteadyStateSettings& s = plan.steadyState;
  EXPECT_EQ(s.blockPeriods, 3);
  EXPECT_EQ(s.blocks, 17);
  EXPECT_EQ(s.precision, 0.04);
  EXPECT_EQ(s.confidence, 0.9);
  EXPECT_EQ(s.starts, 5);
  EXPECT_FALSE(s.rigidStart);
  EXPECT_EQ(s.resonanceTime, 7.5);
  EXPECT_EQ(s.maxTime, 12.5);
  EXPECT_EQ(plan.resolved["steady_state"], study["steady_state"]);
}

}  // namespace
}  // namespace granudamp

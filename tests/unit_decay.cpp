// The free-decay tracker on sampled signals whose maxima are known in closed form: a linear
// oscillator's decay, the same with jitter, a friction (Coulomb) decay, a bed that sticks, a
// checkpoint in the middle, and series too short for a ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "decay_analysis.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kOmega = 2.0 * kPi * 11.77;  // rad/s, undamped natural frequency
constexpr double kX0 = 0.01;                 // m, release displacement

// x0 e^(-a t) cos(w_d t), a = zeta w. Its maxima: x' = 0 where tan(w_d t) = -a / w_d, and
// x > 0 there where w_d t = 2 pi n - atan(a / w_d); n = 0 lies before t = 0, so the first
// maximum sampled is n = 1. Successive maxima fall by exp(a 2 pi / w_d) exactly.
struct ViscousDecay {
  double zeta = 0.0;
  double sign = 1.0;  // -1: released to the negative side (maxima half a cycle later)
  double a() const { return zeta * kOmega; }
  double dampedOmega() const { return kOmega * std::sqrt(1.0 - zeta * zeta); }
  double operator()(double t) const {
    return sign * kX0 * std::exp(-a() * t) * std::cos(dampedOmega() * t);
  }
  double peakTime(int n) const {
    const double cycles = sign > 0.0 ? n : n - 0.5;
    return (2.0 * kPi * cycles - std::atan(a() / dampedOmega())) / dampedOmega();
  }
  double peakAmplitude(int n) const { return (*this)(peakTime(n)); }
};

// m x'' + k x = -F sign(x') from x0 at rest: each half-cycle is a cosine about +-F/k whose
// amplitude falls by 2 F/k, so the maxima at t = 2 pi n / w are x0 - 4 n F/k.
struct CoulombDecay {
  double friction = 0.0;  // m, F/k
  double operator()(double t) const {
    const double halfCycle = std::floor(kOmega * t / kPi);
    const double start = kX0 - 2.0 * halfCycle * friction;  // |x| where this half-cycle began
    const double swing = friction + (start - friction) * std::cos(kOmega * t - halfCycle * kPi);
    return std::fmod(halfCycle, 2.0) == 0.0 ? swing : -swing;
  }
  double peakAmplitude(int n) const { return kX0 - 4.0 * n * friction; }
};

// Feeds x(t) and the bed's relative speed at t, sampled every dt over [0, duration].
template <class Signal, class Speed>
void feed(DecayTracker& tracker, const Signal& x, const Speed& speed, double dt, long from,
          long to) {
  for (long i = from; i < to; ++i) {
    const double t = static_cast<double>(i) * dt;
    tracker.add(t, x(t), speed(t));
  }
}
long samples(double duration, double dt) { return std::lround(duration / dt) + 1; }
constexpr auto kNoBed = [](double) { return 0.0; };

template <class Signal>
DecayAnalysis decayOf(const Signal& x, double dt, double duration, DecaySettings settings = {}) {
  DecayTracker tracker(settings);
  feed(tracker, x, kNoBed, dt, 0, samples(duration, dt));
  return analyzeDecay(tracker);
}

TEST(LogDecrement, IsTheLinearOscillatorsDampingRatio) {
  for (double zeta : {0.001, 0.01, 0.05, 0.3}) {
    const double ratio = std::exp(2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(logDecrementDampingRatio(1.0, 1.0 / ratio), zeta, 1e-14);
    EXPECT_NEAR(logDecrementDampingRatio(3.0, 3.0 / std::pow(ratio, 5), 5), zeta, 1e-14);
  }
  EXPECT_EQ(logDecrementDampingRatio(2.0, 2.0), 0.0);
}


// A linear oscillator's decay, sampled: (zeta, dt, released to the positive side).
class ExactDecay : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(ExactDecay, GivesEveryMaximumAndTheDampingRatio) {
  testing::FloatingPointTraps traps;
  const auto [zeta, dt, sign] = GetParam();
  const ViscousDecay x{zeta, sign};
  const DecaySettings settings;
  const int sampled = 30;  // maxima inside the series, which ends half a cycle after the last
  const double period = 2.0 * kPi / x.dampedOmega();
  const DecayAnalysis decay = decayOf(x, dt, x.peakTime(sampled) + 0.5 * period, settings);
  int expected = 0;  // the floor cuts the heavier decay short
  while (expected < sampled &&
         x.peakAmplitude(expected + 1) >= settings.floorFraction * x.peakAmplitude(1)) {
    ++expected;
  }
  ASSERT_EQ(decay.peakTime.size(), static_cast<std::size_t>(expected));
  EXPECT_EQ(decay.end, expected < sampled ? DecayEnd::BelowFloor : DecayEnd::Running);
  for (int i = 0; i < expected; ++i) {
    EXPECT_NEAR(decay.peakTime[i], x.peakTime(i + 1), dt / 10.0) << "peak " << i;
    EXPECT_NEAR(decay.peakAmplitude[i] / x.peakAmplitude(i + 1), 1.0, 1e-6) << "peak " << i;
  }
  ASSERT_EQ(decay.equivalentDampingRatio.size(), static_cast<std::size_t>(expected - 1));
  for (int i = 0; i + 1 < expected; ++i) {
    // The issue asks for 0.5%; the parabola gives 1e-8 at dt = 1e-4, and 1e-6 also tells the
    // exact formula from delta / 2 pi (0.1% apart at zeta = 0.05).
    EXPECT_NEAR(decay.equivalentDampingRatio[i] / zeta, 1.0, 1e-6) << "cycle " << i;
    EXPECT_NEAR(decay.dampedFrequency[i] * period, 1.0, 1e-5) << "cycle " << i;
    EXPECT_DOUBLE_EQ(decay.ratioAmplitude[i],
                     std::sqrt(decay.peakAmplitude[i] * decay.peakAmplitude[i + 1]));
  }
}
INSTANTIATE_TEST_SUITE_P(ZetaAndStep, ExactDecay,
                         ::testing::Combine(::testing::Values(0.01, 0.05, 0.18),
                                            ::testing::Values(2e-6, 1e-4),
                                            ::testing::Values(1.0, -1.0)));

// The same decay with 0.2% of x0 at 2 kHz and white noise (impacts' jitter), to its end.
class JitteredDecay : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(JitteredDecay, HasNoSpuriousPeaks) {
  testing::FloatingPointTraps traps;
  const auto [zeta, dt] = GetParam();
  const ViscousDecay clean{zeta};
  const double jitter = 2e-3 * kX0;
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0.0, 1e-4 * kX0);
  const auto x = [&](double t) {
    return clean(t) + jitter * std::sin(2.0 * kPi * 2000.0 * t) + noise(random);
  };
  const double duration = 3.0, period = 2.0 * kPi / clean.dampedOmega();
  const DecayAnalysis decay = decayOf(x, dt, duration);
  // Every peak is the next true maximum: the jitter moves it to where the signal has fallen by
  // the jitter, sqrt(2 jitter / A) / w, a tenth of a period at A = 5 jitter, while a lobe of
  // the jitter's making lies a fifth of a period or more from a true maximum.
  for (std::size_t i = 0; i < decay.peakTime.size(); ++i) {
    EXPECT_NEAR(decay.peakTime[i], clean.peakTime(static_cast<int>(i) + 1), 0.1 * period)
        << "peak " << i;
  }
  // None missed while the amplitude is ten times the jitter.
  std::size_t large = 0;
  while (clean.peakTime(static_cast<int>(large) + 2) < duration &&
         clean.peakAmplitude(static_cast<int>(large) + 1) > 10.0 * jitter) {
    ++large;
  }
  EXPECT_GE(decay.peakTime.size(), large);
  if (zeta > 0.02) {
    EXPECT_EQ(decay.end, DecayEnd::ErraticCycle);  // down at the jitter within 3 s
  }
  // Each maximum is raised by up to the jitter: within 1% where it is under 0.4% of it.
  int checked = 0;
  for (std::size_t i = 0; i < decay.ratioAmplitude.size(); ++i) {
    if (decay.ratioAmplitude[i] < jitter / 4e-3) continue;
    EXPECT_NEAR(decay.equivalentDampingRatio[i] / zeta, 1.0, 0.01) << "cycle " << i;
    ++checked;
  }
  EXPECT_GE(checked, 1);
}
INSTANTIATE_TEST_SUITE_P(ZetaAndStep, JitteredDecay,
                         ::testing::Combine(::testing::Values(0.01, 0.05),
                                            ::testing::Values(2e-6, 1e-4)));

// Friction: the amplitude falls by 4 F/k a cycle, so the equivalent damping grows as it falls,
// delta = ln(A / (A - 4 F/k)).
TEST(CoulombDecay, DampingGrowsAsTheAmplitudeFalls) {
  testing::FloatingPointTraps traps;
  const CoulombDecay x{kX0 / 50.0};
  const double period = 2.0 * kPi / kOmega;
  for (double dt : {2e-6, 2e-5}) {
    const DecayAnalysis decay = decayOf(x, dt, 10.5 * period);
    ASSERT_EQ(decay.peakTime.size(), 10u);
    for (int i = 0; i < 10; ++i) {
      // The curvature jumps at each maximum (the friction turns), which the parabola takes
      // for an offset of 0.05 dt.
      EXPECT_NEAR(decay.peakTime[i], (i + 1) * period, dt / 10.0) << "peak " << i;
      EXPECT_NEAR(decay.peakAmplitude[i] / x.peakAmplitude(i + 1), 1.0, 1e-6) << "peak " << i;
    }
    for (int i = 0; i < 9; ++i) {
      const double a = x.peakAmplitude(i + 1);
      const double delta = std::log(a / (a - 4.0 * x.friction));
      const double zeta = delta / std::sqrt(4.0 * kPi * kPi + delta * delta);
      EXPECT_NEAR(decay.equivalentDampingRatio[i] / zeta, 1.0, 1e-5) << "cycle " << i;
      if (i > 0) {
        EXPECT_GT(decay.equivalentDampingRatio[i], decay.equivalentDampingRatio[i - 1]);
      }
    }
  }
}

// Each of the rules that end a decay at the jitter, alone: five maxima of cos(w t) at t = nT,
// then a lobe one period on but 0.25 ms long (a 2 kHz cycle), or one of a full length but
// 1.5 periods on.
TEST(DecayEnd, AtALobeTooShortOrACycleOffItsPeriod) {
  testing::FloatingPointTraps traps;
  const double period = 2.0 * kPi / kOmega, dt = 1e-5;
  const auto shortLobe = [period](double t) {
    if (t < 5.5 * period) return kX0 * std::cos(kOmega * t);
    const double fromPeak = t - 6.0 * period, burst = 1.0 / 2000.0;
    return std::abs(fromPeak) <= 0.5 * burst ? kX0 * std::cos(2.0 * kPi * fromPeak / burst) : 0.0;
  };
  const auto slowCycle = [period](double t) {
    return kX0 * std::cos(t < 5.0 * period ? kOmega * t : kOmega * (t - 5.0 * period) / 1.5);
  };
  for (const DecayAnalysis& decay : {decayOf(shortLobe, dt, 7.0 * period),
                                     decayOf(slowCycle, dt, 7.0 * period)}) {
    ASSERT_EQ(decay.peakTime.size(), 5u);
    EXPECT_NEAR(decay.peakTime.back(), 5.0 * period, dt);  // the slow cycle's kink there
    EXPECT_EQ(decay.end, DecayEnd::ErraticCycle);
  }
}

// A bed that slides (relative speed half the cavity's) while the decay's envelope is above
// `stick` and moves with the cavity (a thousandth of it) below, but for `burst`.
struct StickingBed {
  ViscousDecay decay;
  double stick = 0.0;                  // m
  double burstFrom = 0.0, burstTo = 0.0;  // s, a stretch of sliding after sticking
  double slide = 0.5, stuck = 1e-3;      // of the cavity's speed amplitude
  double operator()(double t) const {
    const double envelope = kX0 * std::exp(-decay.a() * t);
    const bool slides = envelope > stick || (t >= burstFrom && t < burstTo);
    return (slides ? slide : stuck) * kOmega * envelope;
  }
};

DecayAnalysis decayWithBed(const StickingBed& bed, int sampled) {
  const double dt = 1e-4, period = 2.0 * kPi / bed.decay.dampedOmega();
  DecayTracker tracker;
  feed(tracker, bed.decay, bed, dt, 0, samples(bed.decay.peakTime(sampled) + 0.5 * period, dt));
  return analyzeDecay(tracker);
}

TEST(StickAmplitude, IsTheFirstPeakOfTheStuckCycles) {
  testing::FloatingPointTraps traps;
  StickingBed bed{ViscousDecay{0.02}};
  // Between the 8th and 9th maxima, reported as peaks 7 and 8: cycles from peak 8 on stick.
  bed.stick = std::sqrt(bed.decay.peakAmplitude(8) * bed.decay.peakAmplitude(9));
  const DecayAnalysis decay = decayWithBed(bed, 25);
  ASSERT_EQ(decay.peakAmplitude.size(), 25u);
  EXPECT_EQ(decay.stickAmplitude, decay.peakAmplitude[8]);
  const double decrement = decay.peakAmplitude[7] / decay.peakAmplitude[8];
  EXPECT_LT(decay.stickAmplitude, bed.stick);
  EXPECT_GT(decay.stickAmplitude, bed.stick / decrement);
  // Each cycle's velocity amplitude is the cavity's: w times the envelope a quarter cycle on.
  for (std::size_t i = 0; i < decay.cycleVelocityAmplitude.size(); ++i) {
    const double a1 = decay.peakAmplitude[i], a2 = decay.peakAmplitude[i + 1];
    const double quarterOn = a1 * std::pow(a2 / a1, 0.25);
    EXPECT_NEAR(decay.cycleVelocityAmplitude[i] / (kOmega * quarterOn), 1.0, 2e-3)
        << "cycle " << i;
  }
}

TEST(StickAmplitude, CountsOnlyTheStickThatLastsToTheEnd) {
  testing::FloatingPointTraps traps;
  StickingBed bed{ViscousDecay{0.02}};
  bed.stick = std::sqrt(bed.decay.peakAmplitude(8) * bed.decay.peakAmplitude(9));
  // Sliding again inside the cycle from the 14th maximum (peak 13) to the 15th.
  const double period = 2.0 * kPi / bed.decay.dampedOmega();
  bed.burstFrom = bed.decay.peakTime(14) + 0.3 * period;
  bed.burstTo = bed.decay.peakTime(14) + 0.6 * period;
  const DecayAnalysis decay = decayWithBed(bed, 25);
  EXPECT_EQ(decay.stickAmplitude, decay.peakAmplitude[14]);
}

TEST(StickAmplitude, IsTheFirstPeakWhenStuckThroughout) {
  StickingBed bed{ViscousDecay{0.02}};
  bed.stick = 2.0 * kX0;
  const DecayAnalysis decay = decayWithBed(bed, 10);
  EXPECT_EQ(decay.stickAmplitude, decay.peakAmplitude.front());
}

TEST(StickAmplitude, IsNaNWhenTheBedNeverSticksOrThereIsNone) {
  StickingBed sliding{ViscousDecay{0.02}};
  EXPECT_TRUE(std::isnan(decayWithBed(sliding, 10).stickAmplitude));
  StickingBed none{ViscousDecay{0.02}};
  none.slide = none.stuck = 0.0;
  EXPECT_TRUE(std::isnan(decayWithBed(none, 10).stickAmplitude));
}

TEST(CycleRelativeSpeed, IsTheRmsOverTheCycle) {
  testing::FloatingPointTraps traps;
  const ViscousDecay x{0.02};
  const double dt = 1e-4;
  // Alternating 0.1 and 0.3 m/s sample by sample: r.m.s. sqrt(0.05).
  const auto speed = [dt](double t) { return std::lround(t / dt) % 2 == 0 ? 0.1 : 0.3; };
  DecayTracker tracker;
  feed(tracker, x, speed, dt, 0, samples(x.peakTime(6) + 0.05, dt));
  ASSERT_EQ(tracker.cycleRelativeSpeed().size(), 5u);
  for (double rms : tracker.cycleRelativeSpeed()) EXPECT_NEAR(rms, std::sqrt(0.05), 1e-3);
}

// Bitwise equality of two analyses (NaN included).
void expectSameBits(const DecayAnalysis& a, const DecayAnalysis& b) {
  EXPECT_EQ(a.peakTime, b.peakTime);
  EXPECT_EQ(a.peakAmplitude, b.peakAmplitude);
  EXPECT_EQ(a.ratioAmplitude, b.ratioAmplitude);
  EXPECT_EQ(a.equivalentDampingRatio, b.equivalentDampingRatio);
  EXPECT_EQ(a.dampedFrequency, b.dampedFrequency);
  EXPECT_EQ(a.cycleRelativeSpeed, b.cycleRelativeSpeed);
  EXPECT_EQ(a.cycleVelocityAmplitude, b.cycleVelocityAmplitude);
  EXPECT_EQ(std::memcmp(&a.stickAmplitude, &b.stickAmplitude, sizeof(double)), 0);
  EXPECT_EQ(a.end, b.end);
}

TEST(DecayCheckpoint, ContinuesWithTheBitsOfAnUninterruptedRun) {
  testing::FloatingPointTraps traps;
  StickingBed bed{ViscousDecay{0.05}};
  bed.stick = 0.2 * kX0;
  const double dt = 1e-4;
  const long total = samples(3.0, dt);  // past the floor at 1.9 s
  DecayTracker whole;
  feed(whole, bed.decay, bed, dt, 0, total);
  ASSERT_EQ(whole.end(), DecayEnd::BelowFloor);
  ByteWriter wholeBytes;
  whole.save(wholeBytes);
  // Saved after the first sample, inside a lobe with its largest sample's right neighbour
  // pending, just after it, between lobes, and after the decay ended.
  const long atPeak = std::lround(bed.decay.peakTime(5) / dt) + 1;
  for (long split : {1L, 2L, atPeak, atPeak + 1, atPeak + 400, total - 1}) {
    DecayTracker first;
    feed(first, bed.decay, bed, dt, 0, split);
    ByteWriter saved;
    first.save(saved);
    DecayTracker resumed(DecaySettings{0.5, 0.1, 0.5});  // the saved settings replace these
    ByteReader reader(saved.data(), "decay state");
    resumed.load(reader);
    reader.expectEnd();
    feed(resumed, bed.decay, bed, dt, split, total);
    ByteWriter resumedBytes;
    resumed.save(resumedBytes);
    EXPECT_EQ(resumedBytes.data(), wholeBytes.data()) << "split at " << split;
    expectSameBits(analyzeDecay(resumed), analyzeDecay(whole));
  }
  const std::vector<unsigned char> cut(wholeBytes.data().begin(), wholeBytes.data().end() - 1);
  ByteReader truncated(cut, "decay state");
  DecayTracker tracker;
  EXPECT_THROW(tracker.load(truncated), std::invalid_argument);
}

TEST(ShortDecay, HasNoRatios) {
  testing::FloatingPointTraps traps;
  const ViscousDecay x{0.02};
  const double dt = 1e-4;
  DecayTracker tracker;
  const auto expectNoRatios = [&tracker](std::size_t peaks) {
    const DecayAnalysis decay = analyzeDecay(tracker);
    EXPECT_EQ(decay.peakTime.size(), peaks);
    EXPECT_TRUE(decay.ratioAmplitude.empty());
    EXPECT_TRUE(decay.equivalentDampingRatio.empty());
    EXPECT_TRUE(decay.dampedFrequency.empty());
    EXPECT_TRUE(decay.cycleRelativeSpeed.empty());
    EXPECT_TRUE(std::isnan(decay.stickAmplitude));
    EXPECT_EQ(decay.end, DecayEnd::Running);
  };
  expectNoRatios(0);
  tracker.add(0.0, kX0, 0.1);
  expectNoRatios(0);
  const long halfCycle = samples(0.5 / 11.77, dt);  // the release's lobe only
  feed(tracker, x, kNoBed, dt, 1, halfCycle);
  expectNoRatios(0);
  feed(tracker, x, kNoBed, dt, halfCycle, samples(x.peakTime(1) + 0.04, dt));
  expectNoRatios(1);
}

}  // namespace
}  // namespace granudamp

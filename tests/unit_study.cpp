// The pieces of a study alone: the steady-state criterion on synthetic signals, the peak
// search on a response with a known maximum, and the engine's steady-state run.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <vector>

#include "bench_ladders.hpp"
#include "peak_search.hpp"
#include "scene_builders.hpp"
#include "steady_state.hpp"
#include "study_plan.hpp"

namespace granudamp {
namespace {

constexpr double kFrequency = 10.0;  // Hz, of the synthetic signals
constexpr double kDt = 1.0e-4;       // s

struct Verdict {
  int blocks = 0;        // blocks seen when the criterion first held (or the maximum)
  bool converged = false;
  double rms = 0.0;      // over the last `settings.blocks` blocks, as a study measures
};

// Samples x(t) block by block, as runSteadyState does, until the criterion holds.
Verdict judge(const std::function<double(double)>& x, const SteadyStateSettings& settings,
              int maxBlocks) {
  const long blockSteps = std::lround(settings.blockPeriods / kFrequency / kDt);
  std::vector<double> rms, squares;
  Verdict v;
  for (int b = 0; b < maxBlocks; ++b) {
    double sum = 0.0;
    for (long s = 1; s <= blockSteps; ++s) {
      const double value = x(static_cast<double>(b * blockSteps + s) * kDt);
      sum += value * value;
    }
    squares.push_back(sum);
    rms.push_back(std::sqrt(sum / static_cast<double>(blockSteps)));
    v.blocks = b + 1;
    if (isPeriodic(rms, settings)) {
      v.converged = true;
      break;
    }
  }
  double sum = 0.0;
  const int k = std::min<int>(settings.blocks, v.blocks);
  for (int b = v.blocks - k; b < v.blocks; ++b) sum += squares[b];
  v.rms = std::sqrt(sum / static_cast<double>(k * blockSteps));
  return v;
}

SteadyStateSettings criterion() {
  SteadyStateSettings s;
  s.blockPeriods = 5;
  s.blocks = 3;
  s.tolerance = 0.01;
  return s;
}

const double kOmega = 2.0 * M_PI * kFrequency;

TEST(SteadyState, PureSineConvergesAfterTheRequiredBlocks) {
  const Verdict v = judge([](double t) { return std::sin(kOmega * t); }, criterion(), 100);
  EXPECT_TRUE(v.converged);
  EXPECT_EQ(v.blocks, 6);  // the recent 3 and the 3 before them
  EXPECT_NEAR(v.rms, std::sqrt(0.5), 1e-9);
}

TEST(SteadyState, SlowDecayIsWaitedOut) {
  // A transient with a 5 s decay time (Table 1's bare 2M/c): it changes the block r.m.s. by
  // under 1% per block long before it has died out. Agreement of the last three blocks
  // alone stops after 4 blocks, 8.7% high; this criterion waits 12 blocks and ends 1.7%
  // high, the tail of a decay its three windows cannot resolve better (docs/studies.md).
  const double tau = 5.0;
  const auto x = [tau](double t) {
    return std::sin(kOmega * t) + 0.5 * std::exp(-t / tau) * std::sin(2.37 * kOmega * t);
  };
  const Verdict v = judge(x, criterion(), 1000);
  ASSERT_TRUE(v.converged);
  EXPECT_GE(v.blocks, 12);
  EXPECT_NEAR(v.rms / std::sqrt(0.5), 1.0, 2.0 * criterion().tolerance);
}

TEST(SteadyState, LastingBeatNeverConverges) {
  // Two tones 0.7 Hz apart: the block r.m.s. swings with the 1.4 s beat.
  const auto x = [](double t) {
    return std::sin(kOmega * t) + 0.3 * std::sin(2.0 * M_PI * (kFrequency + 0.7) * t);
  };
  EXPECT_FALSE(judge(x, criterion(), 60).converged);
}

TEST(SteadyState, ChaoticAmplitudeNeverConverges) {
  // Each period's amplitude from the logistic map at r = 3.9 (chaotic; r = 4 can round
  // onto 0 in floating point and stay there).
  std::vector<double> amplitude{0.3};
  for (int n = 0; n < 20000; ++n) {
    const double a = amplitude.back();
    amplitude.push_back(3.9 * a * (1.0 - a));
  }
  const auto x = [&amplitude](double t) {
    const auto period = static_cast<std::size_t>(t * kFrequency);
    return (0.5 + amplitude[period]) * std::sin(kOmega * t);
  };
  EXPECT_FALSE(judge(x, criterion(), 60).converged);  // 30 s, the paper preset's limit
}

TEST(SteadyState, AtRestIsSteady) {
  EXPECT_TRUE(judge([](double) { return 0.0; }, criterion(), 10).converged);
}

// The engine: a damper without particles starts on the closed-form steady state of eq. (1)
// and so is periodic from its first blocks, at the closed-form amplitude.
TEST(SteadyStateRun, BarePrimaryStartsOnItsSteadyState) {
  for (const double f : {9.0, 11.5, 11.77, 14.0}) {
    Scene scene = testing::table1Scene(0);
    scene.excitation.frequency = f;
    SteadyStateSettings settings = criterion();
    settings.tolerance = 1e-4;
    const SteadyRun run = runSteadyState(scene, settings);
    const PrimarySystem& p = scene.primary;
    const double w = 2.0 * M_PI * f;
    const double amplitude = scene.excitation.amplitude *
                             std::abs(std::complex<double>(p.stiffness, p.damping * w) /
                                      std::complex<double>(p.stiffness - p.mass * w * w,
                                                           p.damping * w));
    EXPECT_TRUE(run.converged) << f;
    EXPECT_EQ(run.blockRms.size(), 6u) << f;
    EXPECT_NEAR(run.run.rmsDisplacement / (amplitude / std::sqrt(2.0)), 1.0, 1e-4) << f;
    EXPECT_LT(run.run.balance.relativeError, 1e-6) << f;
  }
}

TEST(SteadyStateRun, ContinuingFromASteadyStateNeedsNoTransient) {
  Scene scene = testing::table1Scene(60);
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.2;
  // Below resonance the response is quiet and periodic; at 12.5 Hz this bed's blocks scatter
  // by 5% (chaotic), and whether 2% is reached in 6 s turns on rounding.
  scene.excitation.frequency = 9.0;
  SteadyStateSettings settings;
  settings.blockPeriods = 4;
  settings.tolerance = 0.02;
  settings.maxTime = 6.0;
  const SteadyRun fresh = runSteadyState(scene, settings);
  ASSERT_TRUE(fresh.converged);
  const ContinuationState handed =
      ContinuationState::fromBytes(fresh.end.toBytes());  // through the file format
  const SteadyRun continued = runSteadyState(scene, settings, &handed);
  EXPECT_TRUE(continued.converged);
  EXPECT_EQ(continued.run.settleSteps, 0);
  EXPECT_LT(continued.excitedTime, fresh.excitedTime);
  EXPECT_NEAR(continued.run.rmsDisplacement / fresh.run.rmsDisplacement, 1.0,
              2.0 * settings.tolerance);
  EXPECT_EQ(continued.run.particlesOutside, 0);
  EXPECT_LT(continued.run.balance.relativeError, 1e-3);
}

TEST(SteadyStateRun, PrescribedCavityContinuesToo) {
  // The cavity's motion is given: a continued point starts it at X = 0 again, where the
  // chain's previous point ended (whole periods), with the particles as they were.
  Scene scene = testing::table1Scene(40);
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.2;
  SteadyStateSettings settings;
  settings.blockPeriods = 3;
  settings.blocks = 2;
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

TEST(PeakSearch, RefinesToTheTrueMaximum) {
  const double fPeak = kNatural * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  const double peak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - kZeta * kZeta));
  const std::vector<double> coarse = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5};
  int calls = 0;
  const PeakSearchResult r = findPeak(coarse, 0.01, [&calls](double f) {
    ++calls;
    return resonance(f);
  });
  EXPECT_TRUE(r.bracketed);
  EXPECT_NEAR(r.frequency / fPeak, 1.0, 0.01);
  EXPECT_NEAR(r.value / peak, 1.0, 0.001);
  EXPECT_EQ(r.evaluations, calls);
  // The coarse grid alone is over 10% off in value here: the refinement makes it right.
  EXPECT_GT(std::abs(resonance(11.0) / peak - 1.0), 0.1);
  EXPECT_LE(calls, static_cast<int>(coarse.size()) + refinementEvaluations(1.0, 0.01) + 1);
}

TEST(PeakSearch, SweepOrderDoesNotChangeThePeak) {
  const std::vector<double> up = {9.5, 10.0, 10.5, 11.0, 11.5, 12.0};
  const std::vector<double> down(up.rbegin(), up.rend());
  const PeakSearchResult a = findPeak(up, 0.02, resonance);
  const PeakSearchResult b = findPeak(down, 0.02, resonance);
  EXPECT_EQ(a.frequency, b.frequency);
  EXPECT_EQ(a.value, b.value);
}

TEST(PeakSearch, MaximumAtTheEndOfTheRangeIsReportedUnbracketed) {
  const std::vector<double> coarse = {8.0, 8.5, 9.0, 9.5};
  const PeakSearchResult r = findPeak(coarse, 0.02, resonance);
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.frequency, 9.5);
  EXPECT_EQ(r.evaluations, 4);
}

}  // namespace
}  // namespace granudamp

namespace granudamp {
namespace {

BenchResult rung(const std::string& label, std::vector<std::vector<double>> seedValues,
                 double seconds) {
  BenchResult r;
  r.rung.label = label;
  r.rung.reference = label == "reference";
  int seed = 1;
  for (std::vector<double>& v : seedValues) {
    BenchSample s;
    s.seed = seed++;
    s.values = std::move(v);
    s.seconds = seconds;
    s.particleSteps = 1e6 * seconds;
    r.samples.push_back(std::move(s));
  }
  return r;
}

// The ladder's arithmetic on made-up samples: means, relative standard errors, errors
// against the reference, the Pareto front, the cheapest rung within a tolerance.
TEST(BenchLadder, ErrorsSpreadsAndParetoFront) {
  BenchLadder l;
  l.name = "scene";
  l.results.push_back(rung("reference", {{1.00}, {1.02}}, 10.0));  // mean 1.01, se 0.01
  l.results.push_back(rung("close", {{1.03}, {1.03}}, 5.0));       // 2% off, no spread
  l.results.push_back(rung("far", {{1.21}, {1.21}}, 1.0));         // 19.8% off, cheapest
  l.results.push_back(rung("dominated", {{1.11}, {1.11}}, 6.0));   // slower and worse than close
  judgeLadder(l);
  EXPECT_NEAR(l.results[0].spread, 0.01 / 1.01, 1e-12);
  EXPECT_NEAR(l.results[1].error, 0.02 / 1.01, 1e-12);
  EXPECT_NEAR(l.results[1].uncertainty, 0.01 / 1.01, 1e-12);  // hypot(0, reference spread)
  EXPECT_NEAR(l.results[2].error, 0.20 / 1.01, 1e-12);
  EXPECT_TRUE(l.results[0].pareto);
  EXPECT_TRUE(l.results[1].pareto);
  EXPECT_TRUE(l.results[2].pareto);
  EXPECT_FALSE(l.results[3].pareto);
  EXPECT_EQ(cheapestWithin(l, 0.05), 1);   // 1.98% + 0.99% <= 5%
  EXPECT_EQ(cheapestWithin(l, 0.025), 0);  // only the reference (0 + 0.99%)
  EXPECT_EQ(cheapestWithin(l, 0.005), -1);
  EXPECT_DOUBLE_EQ(l.results[1].particleStepsPerSecond, 1e6);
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
            "block_periods, blocks, tolerance, max_time");
}

TEST(StudyFile, StudyKeysKeepTheirOwnRules) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"blocks", 2.0}};  // an integer written as one
  study["fidelity"] = "fast";
  EXPECT_EQ(studyProblems(study),
            "study.json: /fidelity: must be \"preview\" or \"paper\", got \"fast\"\n"
            "study.json: /steady_state/blocks: must be an integer from 2 to 100, got 2.0");
}

}  // namespace
}  // namespace granudamp

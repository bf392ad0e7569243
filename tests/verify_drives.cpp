// The drives beyond the paper's shaker against closed forms, on the bare primary (Table 1's
// M, k, c; no particles): its free decay, its receptance under a harmonic force, and its
// response to random base and force drives (r.m.s., H1, PSDs). The closed forms are written
// here, not taken from the engine (steady_state's receptance and bareResponse), so that a
// wrong one there fails.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "random_signal.hpp"
#include "real_fft.hpp"
#include "phasor_projection.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"
#include "steady_state.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

Scene bareScene(ExcitationMode mode) {
  Scene scene;
  scene.species.clear();
  scene.excitation.mode = mode;
  scene.time.settle = 0.0;
  return scene;
}

double naturalOmega(const PrimarySystem& p) { return std::sqrt(p.stiffness / p.mass); }
double dampingRatio(const PrimarySystem& p) {
  return p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
}
// x / F of M on k and c, x = Im(R F0 e^(iwt)) for F = F0 sin(wt).
std::complex<double> receptanceAt(const PrimarySystem& p, double omega) {
  return 1.0 / std::complex<double>(p.stiffness - p.mass * omega * omega, p.damping * omega);
}
// x / u of M on k and c whose support moves u.
std::complex<double> transmissibilityAt(const PrimarySystem& p, double omega) {
  return std::complex<double>(p.stiffness, p.damping * omega) * receptanceAt(p, omega);
}

// Released from rest at x0: x = x0 e^(-zeta w t) (cos w_d t + zeta / sqrt(1 - zeta^2)
// sin w_d t), whose maxima lie at t_n = 2 pi n / w_d with x0 e^(-zeta w t_n). 8,500 steps a
// period: Verlet's frequency error (w dt)^2 / 24 is 2e-8, the damper's half-step lag shifts k
// by c dt w^2 / 2 (2e-6 of k) and the peaks' parabolas err by 1e-6 (unit_decay), so 1e-4 on
// the peaks and 0.5% on zeta (the issue's) hold with a wide margin. Measured: zeta to 1e-6,
// the peaks' amplitudes to 2e-6, their times and the damped frequency 1.0e-6 off: the
// damper's force at t_(n+1) takes the half-step velocity, a lag of dt / 2 that stiffens the
// spring by c dt w^2 / 2 and raises w by c dt / 4M = 1.0e-6 (first order in dt, against
// Verlet's 2e-8).
TEST(FreeDecay, BareOscillatorFollowsItsClosedForm) {
  FloatingPointTraps traps;
  Scene scene = bareScene(ExcitationMode::Free);
  scene.primary.initialDisplacement = 0.01;
  scene.time.step = 1.0e-5;
  scene.time.duration = 10.0;  // some 117 cycles, down to 45% of x0
  const RunResult r = runSimulation(scene);
  ASSERT_TRUE(r.decay.has_value());
  const DecayAnalysis& d = *r.decay;
  const PrimarySystem& p = scene.primary;
  const double zeta = dampingRatio(p), omega = naturalOmega(p);
  const double omegaD = omega * std::sqrt(1.0 - zeta * zeta);
  ASSERT_GE(d.peakAmplitude.size(), 110u);
  for (std::size_t n = 0; n < d.peakAmplitude.size(); ++n) {
    const double t = 2.0 * M_PI * static_cast<double>(n + 1) / omegaD;
    EXPECT_NEAR(d.peakTime[n] / t, 1.0, 1e-4) << "peak " << n;
    EXPECT_NEAR(d.peakAmplitude[n] / (0.01 * std::exp(-zeta * omega * t)), 1.0, 1e-4)
        << "peak " << n;
  }
  for (std::size_t i = 0; i < d.equivalentDampingRatio.size(); ++i) {
    EXPECT_NEAR(d.equivalentDampingRatio[i] / zeta, 1.0, 5e-3) << "cycle " << i;
    EXPECT_NEAR(d.dampedFrequency[i] / (omegaD / (2.0 * M_PI)), 1.0, 1e-4) << "cycle " << i;
  }
  EXPECT_TRUE(std::isnan(d.stickAmplitude));  // no bed
  // No work in: the residual is measured against the damper's dissipation (55% of the
  // initial 80 mJ); measured 1e-13, rounding over 1e6 steps.
  EXPECT_LT(r.balance.relativeError, 1e-10);
  EXPECT_GT(r.ledger.primaryDamping, 0.5 * 0.5 * p.stiffness * 0.01 * 0.01);
}

// Without a bed a vertical drive differs from a horizontal one only in the turned cavity and
// gravity, which act on particles alone (the spring's preload is the bed's weight, 0 here):
// the same bits.
TEST(FreeDecay, VerticalWithoutABedIsTheHorizontalBits) {
  FloatingPointTraps traps;
  Scene scene = bareScene(ExcitationMode::Free);
  scene.primary.initialDisplacement = 0.01;
  scene.time.step = 1.0e-5;
  scene.time.duration = 2.0;
  const RunResult horizontal = runSimulation(scene);
  scene.excitation.direction = DriveDirection::Vertical;
  const RunResult vertical = runSimulation(scene);
  EXPECT_EQ(vertical.stateHash, horizontal.stateHash);
  EXPECT_EQ(vertical.rmsDisplacement, horizontal.rmsDisplacement);
  EXPECT_EQ(vertical.ledger.primaryDamping, horizontal.ledger.primaryDamping);
  ASSERT_TRUE(vertical.decay && horizontal.decay);
  EXPECT_EQ(vertical.decay->peakAmplitude, horizontal.decay->peakAmplitude);
  EXPECT_EQ(vertical.decay->peakTime, horizontal.decay->peakTime);
}

// A harmonic force F0 sin(wt) on M, from rest: after 45 s the free vibration is e^(-c t /
// 2M) = 1e-4 of its start, so the window's r.m.s. is |F0 R| / sqrt(2) and x leads F by arg R
// to about 1e-4 (verify_primary's argument for the base drive). 5,000 steps a period: Verlet's
// frequency error is 1.6e-7; the damper's half-step lag (FreeDecay above) raises w by c dt /
// 4M = 1.7e-6, which at resonance turns x's phase by that over zeta, 6.4e-4 rad. Measured:
// the r.m.s. to 5e-6 (8 Hz), 6e-5 (11.77 Hz), 8e-6 (15 Hz); the phase to 1e-7 rad off
// resonance and 6.4e-4 rad at it. runSteadyState starts on the engine's own closed form
// (steady_state's receptance): its r.m.s. against this one (measured to 8e-6) checks that form
// and the start.
class ForceReceptance : public ::testing::TestWithParam<double> {};

TEST_P(ForceReceptance, SteadyRmsAndPhaseAreTheReceptances) {
  FloatingPointTraps traps;
  const double frequency = GetParam(), omega = 2.0 * M_PI * frequency, force = 0.05;
  Scene scene = bareScene(ExcitationMode::Force);
  scene.excitation.forceAmplitude = force;
  scene.excitation.frequency = frequency;
  scene.time.step = 1.0 / (frequency * 5'000);
  scene.time.duration = 60.0;
  scene.time.window = 15.0;
  const std::complex<double> expected = force * receptanceAt(scene.primary, omega);
  const double windowStart = scene.time.duration - measurementWindow(scene).periods / frequency;
  testing::PhasorProjection x(omega), f(omega);
  const SeriesRecorder series{1, [&](const World& world) {
                                if (world.driveTime() <= windowStart + 0.5 * scene.time.step) return;
                                x.add(world.driveTime(), world.cavityPosition());
                                f.add(world.driveTime(), world.primary().drivingForce);
                              }};
  const RunResult r = runSimulation(scene, nullptr, &series);
  EXPECT_NEAR(r.rmsDisplacement / (std::abs(expected) / std::sqrt(2.0)), 1.0, 1e-3);
  EXPECT_NEAR(std::abs(f.phasor()) / force, 1.0, 1e-4);
  EXPECT_NEAR(std::arg(x.phasor() / f.phasor()), std::arg(expected), 1e-3);
  EXPECT_LT(r.balance.relativeError, 1e-10);  // measured 1e-13
  EXPECT_GT(r.ledger.forceWork, 0.0);

  SteadyStateSettings settings;
  settings.maxTime = 4.0;
  const SteadyRun steady = runSteadyState(scene, settings);
  EXPECT_NEAR(steady.run.rmsDisplacement / (std::abs(expected) / std::sqrt(2.0)), 1.0, 1e-3);
}

// Below, at (11.77 Hz) and above the resonance.
INSTANTIATE_TEST_SUITE_P(Frequencies, ForceReceptance, ::testing::Values(8.0, 11.77, 15.0));

// The random drives: a flat one-sided PSD `level` over 5-30 Hz, of the base's acceleration
// (base: x / u is the transmissibility, u's PSD level / (2 pi f)^4) or of the force (x / F
// the receptance). 1e-4 s steps: the damper's lag raises w by c dt / 4M = 1e-5, 4e-3 of the
// resonance's half width zeta. 64 s of transient (e^(-c t / 2M) = 3e-6), then a 256 s window
// in Welch segments of 32 s (0.031 Hz bins, half the resonance's half-power width, 15
// segments) sampled at 128 Hz: segments six times the response's memory 2M / c, so the
// window's leakage biases H1 by under 0.3% away from resonance (measured).
struct RandomCase {
  ExcitationMode mode;
  double level;  // m^2 s^-4 / Hz or N^2 / Hz
};

Scene randomBareScene(const RandomCase& c) {
  Scene scene = bareScene(c.mode);
  scene.excitation.signal = SignalKind::Random;
  scene.time.step = 1.0e-4;
  scene.time.duration = 320.0;
  scene.time.window = 256.0;
  RandomDrive& d = scene.excitation.random;
  d = RandomDrive{c.level, 5.0, 30.0, 7, randomSignalPeriod(320.0), 32.0, 1.0 / 128.0};
  return scene;
}

bool forceDrive(const Scene& scene) { return scene.excitation.mode == ExcitationMode::Force; }

// x over the drive's signal (u or F).
std::complex<double> responseOverInput(const Scene& scene, double frequency) {
  const double omega = 2.0 * M_PI * frequency;
  return forceDrive(scene) ? receptanceAt(scene.primary, omega)
                           : transmissibilityAt(scene.primary, omega);
}

// The one-sided PSD of the drive's signal (u = the acceleration's twice integrated).
double inputPsd(const Scene& scene, double frequency) {
  const double level = scene.excitation.random.level;
  return forceDrive(scene) ? level : level / std::pow(2.0 * M_PI * frequency, 4);
}

// sigma_x^2 over the nominal band: the integral of the input PSD times |x / input|^2 by
// Simpson's rule, 4e5 intervals (the resonance's half width 0.063 Hz spans 1,000).
double nominalResponseVariance(const Scene& scene) {
  const RandomDrive& d = scene.excitation.random;
  const int intervals = 400'000;
  const double h = (d.fHigh - d.fLow) / intervals;
  double sum = 0.0;
  for (int j = 0; j <= intervals; ++j) {
    const double f = d.fLow + j * h;
    const double weight = j == 0 || j == intervals ? 1.0 : j % 2 ? 4.0 : 2.0;
    sum += weight * inputPsd(scene, f) * std::norm(responseOverInput(scene, f));
  }
  return sum * h / 3.0;
}

// The drive's signal as the engine makes it (drive_signal.cpp's synthesis grid: a power of
// two samples, 32 or more a period of f_high).
RandomSignal engineSignal(const Scene& scene) {
  const RandomDrive& d = scene.excitation.random;
  double samples = 1.0;
  while (samples < 32.0 * d.fHigh * d.period) samples *= 2.0;
  return RandomSignal({d.level, d.fLow, d.fHigh, d.seed}, forceDrive(scene) ? 0 : 2, d.period,
                      d.period / samples);
}

// The steady response to this realization of the signal, on its grid: each bin of the signal
// times x / input there (the response to a periodic input, without the transient).
std::vector<double> steadyResponse(const Scene& scene, const RandomSignal& signal) {
  const std::span<const double> input = signal.samples();
  RealFft fft(static_cast<int>(input.size()));
  const auto transformed = fft.forward(input);
  std::vector<std::complex<double>> spectrum(transformed.begin(), transformed.end());
  for (std::size_t k = 1; k < spectrum.size(); ++k) {
    spectrum[k] *= responseOverInput(scene, static_cast<double>(k) / signal.period());
  }
  const auto x = fft.inverse(spectrum);
  std::vector<double> response(x.begin(), x.end());
  for (double& v : response) v /= static_cast<double>(response.size());
  return response;
}

// The mean square of the realized steady response over the run's window.
double realizedWindowVariance(const Scene& scene, const MeasurementWindow& window) {
  const RandomSignal signal = engineSignal(scene);
  const std::vector<double> x = steadyResponse(scene, signal);
  double sum = 0.0;
  long count = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double t = static_cast<double>(j) * signal.sampleInterval();
    if (t <= window.start || t > window.end) continue;
    sum += x[j] * x[j];
    ++count;
  }
  return sum / static_cast<double>(count);
}

// The spectra against the closed forms over the band's bins: how many bins' 95% chi-square
// intervals (psdInterval) hold the input's and the response's PSD, and |H1| and its phase
// where the coherence is above 0.9. There each may err by 4 of Bendat and Piersol's random
// errors (transferMagnitudeError; the phase's, in rad, is the same) plus 0.5% for the
// segments' leakage (measured at most 0.3% where the random error is 0.02%).
struct SpectraAgreement {
  int bins = 0, coherent = 0, inputHeld = 0, responseHeld = 0, transferOutside = 0;
  double worstGain = 0.0, worstPhase = 0.0;  // |H1| / |H| - 1 and rad, coherent bins
};

SpectraAgreement compareSpectra(const Scene& scene, const TransferEstimate& s) {
  SpectraAgreement a;
  const RandomDrive& d = scene.excitation.random;
  for (std::size_t k = 0; k < s.frequency.size(); ++k) {
    const double f = s.frequency[k];
    if (f < d.fLow || f > d.fHigh) continue;
    ++a.bins;
    const std::complex<double> h = responseOverInput(scene, f);
    const double input = inputPsd(scene, f);
    a.inputHeld += psdInterval(s.inputPsd[k], s.segments).contains(input);
    a.responseHeld += psdInterval(s.outputPsd[k], s.segments).contains(input * std::norm(h));
    if (s.coherence[k] <= 0.9) continue;
    ++a.coherent;
    const double gain = std::abs(std::abs(s.h1[k]) / std::abs(h) - 1.0);
    const double phase = std::abs(std::arg(s.h1[k] / h));
    const double bound = 4.0 * transferMagnitudeError(s.coherence[k], s.segments) + 0.005;
    a.transferOutside += gain > bound || phase > bound;
    a.worstGain = std::max(a.worstGain, gain);
    a.worstPhase = std::max(a.worstPhase, phase);
  }
  return a;
}

class RandomBareDrive : public ::testing::TestWithParam<RandomCase> {};

TEST_P(RandomBareDrive, ResponseAndSpectraAreTheClosedForms) {
  FloatingPointTraps traps;
  const Scene scene = randomBareScene(GetParam());
  const RandomSignal signal = engineSignal(scene);
  double worstSignal = 0.0;  // the signal rebuilt here is the engine's
  const SeriesRecorder series{997, [&](const World& world) {
                                const PrimaryState& p = world.primary();
                                const double s = forceDrive(scene) ? p.drivingForce : p.support;
                                worstSignal = std::max(worstSignal,
                                                       std::abs(s - signal.value(world.driveTime())));
                              }};
  const RunResult r = runSimulation(scene, nullptr, &series);
  EXPECT_EQ(worstSignal, 0.0);
  const double nominal = std::sqrt(nominalResponseVariance(scene));
  const double realized = std::sqrt(realizedWindowVariance(scene, r.window));
  // The comparison: the nominal closed form, a process mean, within the run's 95%
  // interval over its blocks (measured: base 1.0884 mm in [0.966, 1.197], force 0.3664 mm in
  // [0.324, 0.404]). Against this realization's steady response over the window the run errs
  // by the damper's lag alone (the resonance moved by 1e-5 against bins 1/512 Hz apart):
  // measured -1.06e-4, -4.8e-5 and -2.3e-5 at 1e-4, 5e-5 and 2.5e-5 s steps, first order.
  EXPECT_TRUE(r.rmsInterval.rms.contains(nominal))
      << r.rmsDisplacement << " in [" << r.rmsInterval.rms.low << ", " << r.rmsInterval.rms.high
      << "], nominal " << nominal;
  EXPECT_NEAR(r.rmsDisplacement / realized, 1.0, 3e-4);
  EXPECT_LT(r.balance.relativeError, 1e-10);  // measured 1e-13
  ASSERT_TRUE(r.spectra.has_value());
  // 800 bins, neighbours correlated through the Hann window: 95 +- 3% (unit_spectral's).
  // Measured: 96% of both PSDs' bins; 798 coherent bins, |H1| within 9% and 0.12 rad where
  // the coherence falls to 0.9 at resonance (1.4 random errors), 0.3% and 0.002 rad off it.
  const SpectraAgreement a = compareSpectra(scene, *r.spectra);
  EXPECT_NEAR(a.inputHeld / static_cast<double>(a.bins), 0.95, 0.03);
  EXPECT_NEAR(a.responseHeld / static_cast<double>(a.bins), 0.95, 0.03);
  EXPECT_GE(a.coherent, 0.99 * a.bins);
  EXPECT_EQ(a.transferOutside, 0) << "worst gain " << a.worstGain << ", phase " << a.worstPhase;
}

INSTANTIATE_TEST_SUITE_P(Drives, RandomBareDrive,
                         ::testing::Values(RandomCase{ExcitationMode::Base, 0.01},
                                           RandomCase{ExcitationMode::Force, 1.0e-4}));

}  // namespace
}  // namespace granudamp

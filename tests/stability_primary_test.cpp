// The primary system without particles against its closed form: the bare resonance growing
// from rest for 60 s (case 7), and 1e8 steps keeping time and position (8).
// Part of the stability suite (`ctest -L stability`, docs/testing.md): hard cases that try to
// break the engine, each within a stated accuracy or stopped with a diagnosis (where, which
// stage, when, what value, and the setting that would work); never silent nonsense.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "hard_cases.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;
using testing::record;

// The steady response of the base-excited oscillator to u = a sin(w t), as a phasor.
std::complex<double> steadyPhasor(const PrimarySystem& p, double a, double w) {
  const std::complex<double> i(0.0, 1.0);
  return a * (p.stiffness + i * p.damping * w) /
         (p.stiffness - p.mass * w * w + i * p.damping * w);
}

// m x'' + c x' + k x = k u + c u' from rest: the steady response plus the decaying free
// motion that cancels it at t = 0.
double bareResponse(const PrimarySystem& p, double a, double w, double t) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> gain = steadyPhasor(p, a, w);
  const double wn = std::sqrt(p.stiffness / p.mass);
  const double zeta = p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double x0 = std::imag(gain), v0 = std::imag(gain * i * w);  // particular, t = 0
  const double A = -x0, B = (-v0 + zeta * wn * A) / wd;
  return std::imag(gain * std::exp(i * w * t)) +
         std::exp(-zeta * wn * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
}

// 7. No particles, zeta = 0.0027, driven at resonance from rest: the amplitude grows along the
// closed-form envelope for 60 s (12 decay times, to the steady 187 a), no blow-up. The bound
// holds the engine's first-order error: the damper acts on half-step velocities, which shifts
// the resonance by c dt / 4m of itself, 3.7e-4 of the amplitude at resonance (measured 3.8e-4).
TEST(BareResonance, GrowsAlongTheClosedFormFor60Seconds) {
  FloatingPointTraps traps;
  Scene scene;
  scene.species.clear();
  scene.time.step = 1.0e-5;
  const double wn = std::sqrt(scene.primary.stiffness / scene.primary.mass);
  scene.excitation.frequency = wn / (2.0 * M_PI);
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  const double w = wn, a = scene.excitation.amplitude;
  const double steady = std::abs(steadyPhasor(scene.primary, a, w));
  double worst = 0.0, largest = 0.0;
  for (long s = 1; s <= 6'000'000; ++s) {
    world.step();
    const double expected = bareResponse(scene.primary, a, w, world.driveTime());
    worst = std::max(worst, std::abs(world.cavityPosition() - expected));
    largest = std::max(largest, std::abs(world.cavityPosition()));
  }
  record("worst_error_over_steady_amplitude", worst / steady);
  record("largest_over_a", largest / a);
  EXPECT_LT(worst / steady, 1e-3);
  EXPECT_GT(largest / a, 100.0);  // the resonance did build up: Q = 1 / (2 zeta) = 186
}

// 8. 1e8 steps of the driven primary: time is n dt exactly, and the motion is still the
// closed form's steady state (no drift of the cavity position).
TEST(LongRun, HundredMillionStepsKeepTimeAndPosition) {
  Scene scene;
  scene.species.clear();
  scene.time.step = 1.0e-5;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  const double w = 2.0 * M_PI * scene.excitation.frequency, a = scene.excitation.amplitude;
  constexpr long kSteps = 100'000'000;
  const long period = std::lround(1.0 / (scene.excitation.frequency * scene.time.step));
  double mean = 0.0, worst = 0.0;
  for (long s = 1; s <= kSteps; ++s) {
    world.step();
    if (s > kSteps - period) {
      mean += world.cavityPosition() / static_cast<double>(period);
      const double expected = bareResponse(scene.primary, a, w, world.driveTime());
      worst = std::max(worst, std::abs(world.cavityPosition() - expected));
    }
  }
  // The drive's time is n dt, not a sum of 1e8 steps (which would be some 2e-6 s off by now
  // and put the support 1e-4 a off its phase): the support is a sin(w n dt), to 1e-9 a.
  const long double exactTime = static_cast<long double>(kSteps) * scene.time.step;
  EXPECT_NEAR(world.primary().support,
              static_cast<double>(a * std::sin(static_cast<long double>(w) * exactTime)), 1e-9 * a);
  const double steady = std::abs(steadyPhasor(scene.primary, a, w));
  record("mean_over_steady_amplitude", std::abs(mean) / steady);
  record("worst_error_over_steady_amplitude", worst / steady);
  EXPECT_LT(std::abs(mean) / steady, 1e-4);
  EXPECT_LT(worst / steady, 1e-4);
}

}  // namespace
}  // namespace granudamp

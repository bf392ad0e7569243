// A damper characterized on a prescribed cavity (SteadyStateSettings::resolveBedForce, the
// characterization study's runs) against closed forms: a bed far below sliding moves with the
// cavity (m_eff = m_bed), one sphere on the two-impact motion gives the impulse train's
// fundamental, and the power into the bed is what the ledger says it dissipated.
#include <gtest/gtest.h>

#include <cmath>

#include "reference_impact_damper.hpp"
#include "scene_builders.hpp"
#include "steady_state.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

Scene prescribedScene(Scene scene, double acceleration, double frequency) {
  const double omega = 2.0 * M_PI * frequency;
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.frequency = frequency;
  scene.excitation.amplitude = acceleration * 9.81 / (omega * omega);
  scene.time.settle = 0.2;
  return scene;
}

SteadyStateSettings characterization(double precision) {
  SteadyStateSettings s;
  s.resolveBedForce = true;
  s.precision = precision;
  s.maxTime = 6.0;
  return s;
}

// Gamma = 0.25, half the friction coefficient 0.52: a packed bed (80 spheres in a cavity two
// diameters wide, in layers across the floor) neither slides nor lifts, so on the fundamental
// it is its own mass. Its contacts' damping still takes a little from the bed's elastic jiggle,
// a real loss (c_eff's interval need not hold 0; Table 1's bed measured 0.013-0.025 N s/m over
// 9-14 Hz): the dashpot's force stays below 2% of the inertial one (measured: m_eff / m_bed
// 1.0013, the dashpot's 1.2%).
TEST(Characterization, PackedBedBelowSlidingMovesWithTheCavity) {
  FloatingPointTraps traps;
  Scene packed = testing::table1Scene(80);
  packed.cavity.width = 0.0125;
  const Scene scene = prescribedScene(packed, 0.25, 11.5);
  const SteadyRun run = runSteadyState(scene, characterization(0.02));
  ASSERT_TRUE(run.run.bedForce.has_value());
  const BedForceEstimate& f = *run.run.bedForce;
  EXPECT_TRUE(run.converged);
  EXPECT_NEAR(f.effectiveMass.value / bedMass(scene), 1.0, 0.01);
  const double omega = 2.0 * M_PI * scene.excitation.frequency;
  EXPECT_LT(std::abs(f.effectiveDamping.value), 0.02 * f.effectiveMass.value * omega);
}

// 30 spheres scattered over the floor roll on it without slipping (Gamma 0.1, mu 0.52): a
// solid sphere rolling on a floor of acceleration A accelerates at 2/7 A (the friction force
// F = m x'' turns it, F r = 2/5 m r^2 (A - x'') / r), so the bed's effective mass is 2/7 of its
// mass. Their rare collisions with each other and the walls bound it at 1% (measured 0.07%).
TEST(Characterization, SpheresRollingOnTheFloorAreTwoSeventhsOfTheirMass) {
  FloatingPointTraps traps;
  const Scene scene = prescribedScene(testing::table1Scene(30), 0.1, 11.5);
  const SteadyRun run = runSteadyState(scene, characterization(0.02));
  ASSERT_TRUE(run.run.bedForce.has_value());
  EXPECT_NEAR(run.run.bedForce->effectiveMass.value / bedMass(scene) / (2.0 / 7.0), 1.0, 0.01);
}

// One frictionless sphere without gravity on the symmetric two-impact motion
// (reference::rigidCavityTwoImpactSolutions): impulses 2 m v at the +x wall's phase theta and
// -2 m v half a period later, whose fundamental is F_s + i F_c = (4 m v w / pi) e^{i theta}:
// m_eff = 4 m v sin(theta) / (pi a w), c_eff = -4 m v cos(theta) / (pi a), and the power
// 1/2 c_eff (a w)^2 is the motion's dissipation. Contacts last ~0.2% of a period: 2% bounds.
TEST(Characterization, OneSphereIsTheTwoImpactImpulseTrain) {
  FloatingPointTraps traps;
  const double radius = 0.003, restitution = 0.6, clearance = 0.02, frequency = 11.2;
  const double amplitude = 3.0e-3, omega = 2.0 * M_PI * frequency;
  Scene scene = testing::table1Scene(1);
  scene.gravity = Vec3::Zero();
  scene.contact.friction = 0.0;
  scene.contact.alpha = alphaFromRestitution(restitution);
  scene.cavity.length = clearance + 2.0 * radius;
  scene = prescribedScene(scene, amplitude * omega * omega / 9.81, frequency);
  const double mass = bedMass(scene);
  const auto solutions =
      reference::rigidCavityTwoImpactSolutions(mass, restitution, clearance, amplitude, omega);
  ASSERT_FALSE(solutions.empty());
  const reference::RigidCavitySolution& s = solutions.front();  // the stable, faster one
  const SteadyRun run = runSteadyState(scene, characterization(0.01));
  ASSERT_TRUE(run.run.bedForce.has_value());
  const BedForceEstimate& f = *run.run.bedForce;
  const double impulse = 4.0 * mass * s.particleSpeed / M_PI;
  const double massExpected = impulse * std::sin(s.phase) / (amplitude * omega);
  const double dampingExpected = -impulse * std::cos(s.phase) / amplitude;
  const double scale = impulse * omega;  // |F1|
  EXPECT_NEAR(f.effectiveMass.value * amplitude * omega * omega,
              massExpected * amplitude * omega * omega, 0.02 * scale);
  EXPECT_NEAR(f.effectiveDamping.value * amplitude * omega, dampingExpected * amplitude * omega,
              0.02 * scale);
  EXPECT_NEAR(f.power.value / s.power, 1.0, 0.02);
  // The power is the fundamental's alone: the cavity's velocity has no harmonics.
  EXPECT_NEAR(0.5 * f.effectiveDamping.value * std::pow(amplitude * omega, 2) / f.power.value,
              1.0, 2e-3);
}

// Sliding and impacting (Gamma = 2.5, 30 spheres): over the same window the walls' work is the
// contacts' dissipation, the bed's stored energy returning to itself over whole periods (the
// ledger's balance is 1e-4 of the work, verify_energy). 1% of the power bounds the stored
// energy's period-to-period swing over a window of 20 periods and more.
TEST(Characterization, PowerInputIsTheLedgersDissipationOverTheWindow) {
  FloatingPointTraps traps;
  const Scene scene = prescribedScene(testing::table1Scene(30), 2.5, 11.5);
  const SteadyRun run = runSteadyState(scene, characterization(0.05));
  ASSERT_TRUE(run.run.bedForce.has_value());
  const BedForceEstimate& f = *run.run.bedForce;
  EXPECT_GT(f.power.value, 0.0);
  EXPECT_NEAR(f.dissipatedPower / f.power.value, 1.0, 0.01);
  EXPECT_NEAR(run.run.powerInput / f.power.value, 1.0, 1e-4);  // blocks differ by a step at most
}

}  // namespace
}  // namespace granudamp

// The primary system: the bare base-excited oscillator (no particles) and the single-particle
// impact damper against Masri and Caughey's two-impacts-per-cycle solution.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_law.hpp"
#include "reference_impact_damper.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

// No particles: after the transient (time constant 2M/c = 5 s, so 45 s leaves 1e-4 of it)
// the r.m.s. of x is the closed-form amplitude / sqrt(2). 0.1% is the bound; the
// Verlet phase error at 1e4 steps per period is far below it.
class BareOscillator : public ::testing::TestWithParam<double> {};

TEST_P(BareOscillator, SteadyRmsMatchesClosedForm) {
  FloatingPointTraps traps;
  Scene scene;
  scene.species.clear();
  scene.excitation.frequency = GetParam();
  scene.time.step = 1.0e-5;
  scene.time.settle = 0.0;
  scene.time.duration = 60.0;
  scene.time.window = 15.0;
  const RunResult r = runSimulation(scene);
  const reference::Oscillator o{scene.primary.mass, scene.primary.stiffness,
                                scene.primary.damping};
  const double expected = reference::baseExcitedAmplitude(
                              o, scene.excitation.amplitude, 2.0 * M_PI * GetParam()) /
                          std::sqrt(2.0);
  EXPECT_NEAR(r.rmsDisplacement / expected, 1.0, 1e-3);
  EXPECT_EQ(r.particleCount, 0);
  EXPECT_LT(r.balance.relativeError, 1e-6);
}

// Below, at (11.77 Hz) and above the resonance.
INSTANTIATE_TEST_SUITE_P(Frequencies, BareOscillator, ::testing::Values(8.0, 11.77, 15.0));

// One heavy frictionless particle (mass ratio 0.1, e = 0.8), no gravity, stiff walls (contact
// time ~0.2% of a period). Where the simulated steady motion has exactly two impacts per
// cycle, the primary's r.m.s. matches the symmetric instantaneous-impact solution within 3%
// (the bound; the finite contact time is the difference). Of the two solutions the
// reference finds at each point (a stable and an unstable branch) the simulation must land on
// one: they differ by a factor 2-4, so matching the closer one is a real check.
struct DamperPoint {
  double frequency;  // Hz
  double clearance;  // m, particle travel between the walls
};

class SingleParticleDamper : public ::testing::TestWithParam<DamperPoint> {};

TEST_P(SingleParticleDamper, MatchesMasriCaugheyTwoImpactSolution) {
  FloatingPointTraps traps;
  const auto [frequency, clearance] = GetParam();
  const double radius = 0.005, mass = 0.1 * 0.293, restitution = 0.8;
  Scene scene;
  scene.gravity = Vec3::Zero();
  const Material heavy{mass / (4.0 / 3.0 * M_PI * std::pow(radius, 3)), 2.0e11, 0.3};
  scene.species = {Species{radius, heavy, 1}};
  scene.cavity = CavityGeometry{clearance + 2 * radius, 0.03, 0.03, heavy};
  scene.contact.friction = 0.0;
  scene.contact.alpha = alphaFromRestitution(restitution);
  scene.contact.stiffnessParticle = 1.0e9;
  scene.contact.stiffnessWall = 1.0e9;
  scene.excitation.frequency = frequency;
  scene.time.step = 4.0e-6;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);

  const double settleTime = 15.0, measureTime = 10.0;
  testing::WallImpacts walls(scene.cavity.length, clearance);
  int impacts = 0;
  double sumSquares = 0.0;
  long samples = 0;
  while (world.driveTime() < settleTime + measureTime) {
    world.step();
    const bool struck = walls.struck(world);
    if (world.driveTime() > settleTime) {
      impacts += struck;
      sumSquares += world.cavityPosition() * world.cavityPosition();
      ++samples;
    }
  }
  const double rms = std::sqrt(sumSquares / static_cast<double>(samples));
  EXPECT_NEAR(impacts / (measureTime * frequency), 2.0, 0.01);

  const reference::Oscillator o{scene.primary.mass, scene.primary.stiffness,
                                scene.primary.damping};
  const auto solutions = reference::twoImpactSolutions(
      o, mass, restitution, clearance, scene.excitation.amplitude, 2.0 * M_PI * frequency);
  ASSERT_EQ(solutions.size(), 2u);
  const double closest = std::abs(solutions[0].rms - rms) < std::abs(solutions[1].rms - rms)
                             ? solutions[0].rms
                             : solutions[1].rms;
  EXPECT_NEAR(rms / closest, 1.0, 0.03);
}

INSTANTIATE_TEST_SUITE_P(TwoImpactRegime, SingleParticleDamper,
                         ::testing::Values(DamperPoint{9.0, 0.02}, DamperPoint{10.0, 0.04}));

}  // namespace
}  // namespace granudamp

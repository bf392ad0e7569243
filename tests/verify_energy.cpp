// Energy: conservation in the conservative limit and the full balance with every dissipative
// term on. The ledger books each force's work with the trapezoid rule on the forces the
// integrator applied, so only the integrator's error in the Hertz springs remains.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "scene_builders.hpp"
#include "simulation.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

// alpha = 0, mu = 0, c = 0: 120 particles colliding in the Table-1 cavity (with gravity and
// the primary free to move) keep their total energy over 1e5 steps of 1 us (about 100 steps
// per collision; the drift of the symplectic Verlet scheme stays bounded and falls as dt^2).
// The drift is measured against the kinetic energy put in: gravity's zero is arbitrary.
TEST(EnergyConservation, ElasticFrictionlessBoxKeepsTotalEnergy) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(120);
  scene.contact.alpha = 0.0;
  scene.contact.friction = 0.0;
  scene.primary.damping = 0.0;
  scene.excitation.amplitude = 0.0;
  scene.time.step = 1.0e-6;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  testing::stir(world, 0.3);
  const EnergyState initial = world.energyState();
  const double scale = initial.translational;
  double worst = 0.0;
  for (int s = 1; s <= 100'000; ++s) {
    world.step();
    if (s % 1000 == 0) {
      worst = std::max(worst, std::abs(world.energyState().total() - initial.total()) / scale);
    }
  }
  EXPECT_LT(worst, 1e-5);
  // The test is not vacuous: energy moved between its stores.
  const EnergyState final = world.energyState();
  EXPECT_GT(std::abs(final.gravity - initial.gravity), 1e-2 * scale);
  EXPECT_GT(final.primaryKinetic + final.primarySpring, 0.0);
}

// Everything on (Tsuji damping, Mindlin friction with rotation, primary damper, base
// excitation): work in = stored change + dissipated within 1e-4 over settling and shaking,
// with the contact law in double and in single precision (its roundings, 6e-8 a force, must
// not open the balance).
void expectBalanceClosesWithAllDissipationOn(ForcePrecision precision) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(100);
  scene.time.settle = 0.1;
  scene.time.duration = 0.3;
  scene.time.window = 0.1;
  scene.contact.precision = precision;
  const RunResult r = runSimulation(scene);
  EXPECT_LT(r.balance.relativeError, 1e-4);
  // Each dissipative channel took part, so each is checked by the balance.
  EXPECT_GT(r.ledger.normalDamping, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.ledger.friction, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.ledger.primaryDamping, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.balance.workIn, 0.0);
}

TEST(EnergyBalance, ClosesWithAllDissipationOn) {
  expectBalanceClosesWithAllDissipationOn(ForcePrecision::Double);
}

TEST(EnergyBalance, ClosesWithAllDissipationOnInSinglePrecision) {
  expectBalanceClosesWithAllDissipationOn(ForcePrecision::Single);
}

// The same balance in the prescribed (shaker) mode, where the walls put the work in. What is
// left over is the integrator's error in the Hertz springs, which damping makes asymmetric
// between loading and unloading: it must fall as dt^2 (halving the step divides it by 4).
TEST(EnergyBalance, ClosesInPrescribedModeAndConvergesAtSecondOrder) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(100);
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.amplitude = 3.0e-3;
  scene.time.settle = 0.1;
  scene.time.duration = 0.3;
  scene.time.window = 0.1;
  const RunResult coarse = runSimulation(scene);
  EXPECT_LT(coarse.balance.relativeError, 1e-4);
  EXPECT_GT(coarse.balance.workIn, 0.0);
  EXPECT_GT(coarse.powerInput, 0.0);
  scene.time.step /= 2.0;
  const RunResult fine = runSimulation(scene);
  const double order = std::log2(coarse.balance.residual / fine.balance.residual);
  EXPECT_GT(order, 1.5);
  EXPECT_LT(order, 2.5);
}

}  // namespace
}  // namespace granudamp

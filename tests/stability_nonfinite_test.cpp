// The step's check of non-finite values (case 9): a NaN or infinity in a particle's state,
// two coincident centres and a non-finite primary, each stopped and named.
// Part of the stability suite (`ctest -L stability`, docs/testing.md): hard cases that try to
// break the engine, each within a stated accuracy or stopped with a diagnosis (where, which
// stage, when, what value, and the setting that would work); never silent nonsense.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "scene_builders.hpp"
#include "simulation_error.hpp"

namespace granudamp {
namespace {

// 9. A NaN or infinity put into a particle's state stops the next step, naming that particle
// (not a neighbour it poisoned), the stage and the step.
TEST(NonFinite, StopsTheStepItAppearsInNamingTheParticle) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    for (const int field : {0, 1, 2}) {  // position, velocity, angular velocity
      SCOPED_TRACE(std::to_string(bad) + " in field " + std::to_string(field));
      Scene scene = testing::table1Scene(100);
      World world(scene, placeParticles(scene));
      world.setDrive(CavityDrive::Held);
      for (int s = 0; s < 20'000; ++s) world.step();  // a settled bed: every particle touches
      ParticleStore& p = world.mutableParticles();
      const int victim = 37;
      Matrix3X& target = field == 0 ? p.position : field == 1 ? p.velocity : p.angularVelocity;
      target(1, victim) = bad;
      const long step = world.stepIndex();
      try {
        world.step();
        FAIL() << "the step went on";
      } catch (const SimulationError& e) {
        const Diagnosis& d = e.diagnosis();
        EXPECT_EQ(d.where, "particle " + std::to_string(p.id[victim]));
        EXPECT_EQ(d.step, step + 1);
        // The phase and the stage, as docs/physics.md promises them.
        EXPECT_EQ(d.stage, "settling, contact forces");
        EXPECT_FALSE(d.advice.empty());
      }
    }
  }
}

// Two centres at the same point (a hand-built state, or two particles fed the same position):
// the pair has no normal. The step stops at once with a diagnosis naming one of the two, not
// a bed of NaNs later. And a primary mass driven to a non-finite state (an infinite spring)
// is named as the primary, with its quantity.
TEST(NonFinite, CoincidentCentresAndANonFinitePrimaryAreNamed) {
  Scene scene = testing::isolatedScene(3);
  World world = testing::worldWith(
      scene, {Vec3(0.05, 0.05, 0.05), Vec3(0.05, 0.05, 0.05), Vec3(0.02, 0.02, 0.02)},
      {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  try {
    world.step();
    FAIL() << "the step went on with two coincident centres";
  } catch (const SimulationError& e) {
    const Diagnosis& d = e.diagnosis();
    EXPECT_TRUE(d.where == "particle 0" || d.where == "particle 1") << d.where;
    EXPECT_EQ(d.stage, "settling, contact forces");
    EXPECT_EQ(d.step, 1);
    EXPECT_FALSE(d.advice.empty());
  }

  Scene primary = testing::table1Scene(0);
  primary.primary.stiffness = std::numeric_limits<double>::infinity();
  World bare(primary, placeParticles(primary));
  bare.setDrive(CavityDrive::Coupled);
  try {
    for (int k = 0; k < 10; ++k) bare.step();
    FAIL() << "the step went on with a non-finite primary";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.diagnosis().where, "primary");
    EXPECT_EQ(e.diagnosis().quantity, "primary displacement");
  }
}

}  // namespace
}  // namespace granudamp

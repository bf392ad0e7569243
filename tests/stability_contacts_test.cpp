// Contacts under violent motion: the box at 16 g (case 2), an overlap past the limit and the
// step its advice names (2b), and the neighbour search against brute force in a shaken bed of
// two sizes (6).
// Part of the stability suite (`ctest -L stability`, docs/testing.md): hard cases that try to
// break the engine, each within a stated accuracy or stopped with a diagnosis (where, which
// stage, when, what value, and the setting that would work); never silent nonsense.
#include <gtest/gtest.h>

#include <string>

#include "case_loader.hpp"
#include "hard_cases.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"
#include "simulation_error.hpp"

namespace granudamp {
namespace {

using nlohmann::json;
using testing::FloatingPointTraps;
using testing::record;
using testing::table1;
using testing::with;

class ViolentShaking : public ::testing::TestWithParam<const char*> {};

// 2. a = 10 mm at 20 Hz (the box at 16 g) with the Table-1 bed, along x and along y (the bed
// thrown at the ceiling and slammed onto the floor): nothing tunnels through a moving wall,
// overlaps stay below 5% of the radius; with a tighter overlap limit the run stops and says
// where. (Measured: overlap 0.044 / 0.037 of r, balance 2.5e-4 both ways.)
TEST_P(ViolentShaking, KeepsEveryParticleInsideAndOverlapsSmall) {
  FloatingPointTraps traps;
  const json violent = with(table1(), {{"excitation.direction", GetParam()},
                                       {"excitation.mode", "prescribed"},
                                       {"excitation.amplitude", 0.01},
                                       {"excitation.frequency", 20.0},
                                       {"time.settle", 0.2},
                                       {"time.duration", 0.5},
                                       {"time.window", 0.25}});
  const RunResult r = runSimulation(resolveCase(violent, "hard.json").scene);
  record("max_overlap_ratio", r.maxOverlapRatio);
  record("balance_error", r.balance.relativeError);
  EXPECT_EQ(r.particlesOutside, 0);
  EXPECT_LT(r.maxOverlapRatio, 0.05);
  EXPECT_GT(r.maxOverlapRatio, 0.005);  // the impacts were violent: not a quiet run
  EXPECT_LT(r.balance.relativeError, 1e-3);

  Scene tight = resolveCase(violent, "hard.json").scene;
  tight.limits.maxOverlapRatio = 0.5 * r.maxOverlapRatio;
  try {
    runSimulation(tight);
    FAIL() << "the run crossed the overlap limit without stopping";
  } catch (const SimulationError& e) {
    const Diagnosis& d = e.diagnosis();
    EXPECT_EQ(d.where.rfind("contact ", 0), 0u) << d.where;
    EXPECT_EQ(d.quantity, "overlap / radius");
    EXPECT_GT(d.value, tight.limits.maxOverlapRatio);
    EXPECT_GT(d.step, 0);
    EXPECT_FALSE(d.advice.empty());
    EXPECT_NE(d.stage.find("contact forces"), std::string::npos) << d.stage;
  }
}

INSTANTIATE_TEST_SUITE_P(Directions, ViolentShaking, ::testing::Values("horizontal", "vertical"));

// 2b. An overlap past the limit because the step is far too long for the impact (one sphere at
// 2 m/s into a wall, 1e-4 s steps, about one a contact): the run stops advising a step, and
// at that step the same impact stays under the limit and rebounds elastically.
TEST(OverlapFailure, AdvisesAStepThatWorks) {
  FloatingPointTraps traps;
  Scene scene = testing::isolatedScene(1);
  scene.limits.maxOverlapRatio = 0.05;  // the elastic impact's own peak is 0.026 radii
  const double speed = 2.0, r = 0.003;
  const auto impact = [&](double step) {
    scene.time.step = step;
    World world = testing::worldWith(scene, {Vec3(r + 1e-3, 0.05, 0.05)}, {Vec3(-speed, 0, 0)});
    for (double t = 0.0; t < 2e-3; t += step) world.step();
    return world;
  };
  Remedy advised;
  double named = 0.0;  // the step the advice prints, as a user would type it
  try {
    impact(1e-4);
    FAIL() << "the overlap limit was crossed without stopping";
  } catch (const SimulationError& e) {
    const Diagnosis& d = e.diagnosis();
    EXPECT_EQ(d.quantity, "overlap / radius");
    EXPECT_EQ(d.where, "contact 0-left wall (x = 0)");
    advised = d.remedy;
    ASSERT_EQ(advised.kind, Remedy::Kind::ShortenStep) << d.advice;
    const std::string lead = "the time step 0.0001 s should be at most ";
    ASSERT_NE(d.advice.find(lead), std::string::npos) << d.advice;
    named = std::stod(d.advice.substr(d.advice.find(lead) + lead.size()));
    EXPECT_NEAR(named / advised.maxStep, 1.0, 1e-3) << d.advice;  // printed to 4 digits
    EXPECT_GE(advised.impactSpeed, speed);  // it bounds the speed that caused the overlap
  }
  const World world = impact(named);
  EXPECT_LT(world.maxOverlapRatio(), scene.limits.maxOverlapRatio);
  EXPECT_NEAR(world.particles().velocity(0, 0) / speed, 1.0, 0.01);
}

// 6. r = 3.0 and 6.5 mm in one shaken bed: every 50 steps the contacts the world computed are
// exactly the overlapping pairs and wall contacts found by brute force.
TEST(MixedSizes, NeighbourSearchMissesNoContactWhileShaken) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(0);
  scene.cavity = CavityGeometry{0.1, 0.06, 0.04, testing::acrylic()};
  scene.species = {Species{0.003, testing::acrylic(), 60}, Species{0.0065, testing::acrylic(), 10}};
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.amplitude = 0.001;
  scene.excitation.frequency = 11.0;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  for (int s = 0; s < 250'000; ++s) world.step();  // settles (0.5 s) into a bed
  world.setDrive(CavityDrive::Prescribed);
  const double extent[3] = {scene.cavity.length, scene.cavity.height, scene.cavity.width};
  long checked = 0;
  for (int s = 1; s <= 100'000; ++s) {
    world.step();
    if (s % 50 != 0) continue;
    const ParticleStore& p = world.particles();
    long expected = 0;
    for (int i = 0; i < p.size(); ++i) {
      for (int j = i + 1; j < p.size(); ++j) {
        expected += (p.position.col(i) - p.position.col(j)).norm() < p.radius[i] + p.radius[j];
      }
      Vec3 x = p.position.col(i);
      x.x() -= world.cavityPosition();
      for (int axis = 0; axis < 3; ++axis) {
        expected += x[axis] < p.radius[i];
        expected += x[axis] > extent[axis] - p.radius[i];
      }
    }
    ASSERT_EQ(world.contactCount(), expected) << "step " << s;
    checked += expected;
  }
  record("contacts_checked", static_cast<double>(checked));
  EXPECT_GT(checked, 2000 * 35);  // a bed, not a gas: contacts for half the particles or more
}

}  // namespace
}  // namespace granudamp

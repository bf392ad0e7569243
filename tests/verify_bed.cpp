// A settled bed of 200 Table-1 particles, and determinism of whole runs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scene_builders.hpp"
#include "simulation.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

// Dropped from the placement lattice, the bed comes to rest: translational kinetic energy
// keeps falling, to below 1e-5 of its peak, nothing leaves the cavity, overlaps stay below 1% of
// the radius. Spin about a contact normal meets no resistance in this model (no rolling or
// twisting friction, as in the paper), so some rotation persists; it stays tiny.
TEST(SettledBed, ComesToRestInsideTheCavity) {
  FloatingPointTraps traps;
  const Scene scene = testing::table1Scene(200);
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  const double initialGravity = world.energyState().gravity;
  double peak = 0.0;
  std::vector<double> samples;  // translational KE at 0.1, 0.4, 0.8 s
  const long steps = 400'000;   // 0.8 s
  for (long s = 1; s <= steps; ++s) {
    world.step();
    if (s % 1000 == 0) {
      const EnergyState e = world.energyState();
      peak = std::max(peak, e.translational + e.rotational);
      if (s == steps / 8 || s == steps / 2 || s == steps) samples.push_back(e.translational);
    }
  }
  ASSERT_EQ(samples.size(), 3u);
  // What the fall released bounds the kinetic energy it ever had, and the bed, dropped from
  // rest, had a good part of it before the contacts took it (measured: 27%, sampled every
  // 1000 steps).
  const double released = initialGravity - world.energyState().gravity;
  EXPECT_LT(peak, released);
  EXPECT_GT(peak, 0.1 * released);
  EXPECT_LT(samples[1], 0.1 * samples[0]);
  EXPECT_LT(samples[2], samples[1]);  // still falling: no jitter growth
  EXPECT_LT(samples[2], 1e-5 * peak);
  EXPECT_LT(world.energyState().rotational, 1e-4 * peak);
  EXPECT_EQ(world.particlesOutside(), 0);
  EXPECT_LT(world.maxOverlapRatio(), 0.01);
}

// The same input gives the same run, bit for bit (state, energies, measurements).
TEST(Determinism, SameInputSameResultBitForBit) {
  Scene scene = testing::table1Scene(60);
  scene.time.settle = 0.02;
  scene.time.duration = 0.1;
  scene.time.window = 0.09;
  const RunResult a = runSimulation(scene);
  const RunResult b = runSimulation(scene);
  EXPECT_EQ(a.rmsDisplacement, b.rmsDisplacement);
  EXPECT_EQ(a.maxDisplacement, b.maxDisplacement);
  EXPECT_EQ(a.powerInput, b.powerInput);
  EXPECT_EQ(a.finalEnergy.total(), b.finalEnergy.total());
  EXPECT_EQ(a.ledger.friction, b.ledger.friction);
  EXPECT_EQ(a.stateHash, b.stateHash);
  EXPECT_EQ(a.neighborRebuilds, b.neighborRebuilds);
  // Recording frames changes nothing in the dynamics.
  int frames = 0;
  const FrameRecorder recorder{frameSteps(scene, 0.01, 0.05), [&frames](const World&) { ++frames; }};
  EXPECT_EQ(runSimulation(scene, &recorder).stateHash, a.stateHash);
  EXPECT_EQ(frames, 5);  // t = 0.06, 0.07, ..., 0.10 s: the span's end, not its start
  // A different seed is a different run.
  scene.seed = 2;
  EXPECT_NE(runSimulation(scene).stateHash, a.stateHash);
}

// One bed on a team of threads gives the one-thread bits for any team: the particles'
// state, the energy ledger and the overlap record, for every model (spins or not, each
// tangential law) and for beds of two radii, through renumbering and neighbour rebuilds.
// Three threads on 600 spheres put contacts across every part's border: the additions that
// wait for an earlier thread (and those sent to a later one) are exercised every step.
TEST(Determinism, AnyThreadCountGivesTheOneThreadBits) {
  FloatingPointTraps traps;
  struct Variant {
    const char* name;
    TangentialModel tangential;
    bool rotation;
    bool twoSizes;
  };
  for (const Variant& v : {Variant{"mindlin", TangentialModel::Mindlin, true, false},
                           Variant{"sliding", TangentialModel::Sliding, true, false},
                           Variant{"no rotation", TangentialModel::Mindlin, false, false},
                           Variant{"two radii", TangentialModel::Mindlin, true, true}}) {
    Scene scene = testing::table1Scene(600);
    scene.cavity.length *= 2.0;
    scene.cavity.width *= 1.5;
    scene.contact.tangential = v.tangential;
    scene.contact.rotation = v.rotation;
    scene.excitation.mode = ExcitationMode::Prescribed;
    if (v.twoSizes) {
      scene.species = {Species{0.003, scene.species[0].material, 400},
                       Species{0.002, scene.species[0].material, 200}};
    }
    scene.sortInterval = 2;  // renumber often
    const World start(scene, placeParticles(scene));
    std::vector<World> worlds;
    for (const int threads : {1, 2, 3}) {
      World world = start;
      world.setThreads(threads);
      world.setDrive(CavityDrive::Held);
      for (int s = 0; s < 12'000; ++s) world.step();  // falling and landing
      world.setDrive(CavityDrive::Prescribed);
      for (int s = 0; s < 2'000; ++s) world.step();
      worlds.push_back(std::move(world));
    }
    const World& one = worlds[0];
    ASSERT_GT(one.contactCount(), 150) << v.name;  // landed: contacts to split
    ASSERT_GT(one.neighborRebuilds(), 3) << v.name;
    for (std::size_t k = 1; k < worlds.size(); ++k) {
      const World& team = worlds[k];
      EXPECT_EQ(stateHash(team), stateHash(one)) << v.name << ", " << team.threads() << " threads";
      EXPECT_TRUE(team.particles().angularVelocity == one.particles().angularVelocity) << v.name;
      EXPECT_EQ(team.ledger().friction, one.ledger().friction) << v.name;
      EXPECT_EQ(team.ledger().normalDamping, one.ledger().normalDamping) << v.name;
      EXPECT_EQ(team.ledger().wallWork, one.ledger().wallWork) << v.name;
      EXPECT_EQ(team.maxOverlapRatio(), one.maxOverlapRatio()) << v.name;
      EXPECT_EQ(team.energyState().total(), one.energyState().total()) << v.name;
    }
  }
}

}  // namespace
}  // namespace granudamp

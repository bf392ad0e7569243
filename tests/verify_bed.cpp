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
  EXPECT_GT(peak, 0.0);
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

}  // namespace
}  // namespace granudamp

// The bed at the loader's limits: a dense bed at rest for 10 s (case 3), no particle, one and
// the placement lattice's capacity (5), and extreme but legal parameters (10).
// Part of the stability suite (`ctest -L stability`, docs/testing.md): hard cases that try to
// break the engine, each within a stated accuracy or stopped with a diagnosis (where, which
// stage, when, what value, and the setting that would work); never silent nonsense.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "drive_frame.hpp"
#include "hard_cases.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"

namespace granudamp {
namespace {

using nlohmann::json;
using testing::FloatingPointTraps;
using testing::latticeCapacity;
using testing::record;
using testing::refusal;
using testing::table1;
using testing::with;

// 3. A dense bed (a narrow cavity filled to the top of its placement lattice, so that every
// particle is caged by its neighbours) left at rest for 10 s: no jitter grows and, with
// friction, nothing creeps. (In a sparse bed a sphere on the floor rolls on for ever: the
// model, like the paper's, has no rolling resistance.)
TEST(BedAtRest, StaysStillForTenSeconds) {
  FloatingPointTraps traps;
  json narrow = with(table1(), {{"cavity.length", 0.024}, {"cavity.width", 0.024},
                                {"time.step", "auto"}, {"time.steps_per_contact", 12}});
  narrow = with(narrow, {{"particles.count", latticeCapacity(narrow)}});
  Scene scene = resolveCase(narrow, "hard.json").scene;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  const long perSecond = std::lround(1.0 / scene.time.step);
  const double radius = scene.species[0].radius;
  const double scale = 9.81 * world.particles().mass.sum() * radius;  // J: the bed lifted by r
  for (long s = 0; s < 2 * perSecond; ++s) world.step();  // settles
  const Matrix3X settled = world.particles().position;
  double worstKinetic = 0.0, firstSecond = 0.0, lastSecond = 0.0;
  for (long s = 1; s <= 8 * perSecond; ++s) {
    world.step();
    if (s % 1000 == 0) {
      const EnergyState e = world.energyState();
      const double kinetic = e.translational + e.rotational;
      worstKinetic = std::max(worstKinetic, kinetic);
      if (s <= perSecond) firstSecond = std::max(firstSecond, kinetic);
      if (s > 7 * perSecond) lastSecond = std::max(lastSecond, kinetic);
    }
  }
  EXPECT_LT(worstKinetic / scale, 1e-6);
  EXPECT_LT(lastSecond, 1.5 * firstSecond);  // no jitter grows: what motion there is fades
  // Every particle resting on others is caged and carries load: none may creep. The floor
  // layer is exempt: a rattler there may roll (no rolling resistance, as in the paper's model;
  // 3 of its 12 did, by up to 0.8 r).
  const Eigen::VectorXd moved = (world.particles().position - settled).colwise().norm();
  double creep = 0.0;
  int resting = 0;
  for (int i = 0; i < world.particles().size(); ++i) {
    if (settled(1, i) < 1.5 * radius) continue;
    creep = std::max(creep, moved[i]);
    ++resting;
  }
  EXPECT_LT(creep / radius, 1e-5);
  EXPECT_GT(resting, 40);
  record("particles", world.particles().size());
  record("resting_on_others", resting);
  record("worst_kinetic_over_mgr", worstKinetic / scale);
  record("creep_over_radius", creep / radius);
  record("kinetic_first_second_over_last", firstSecond / lastSecond);
  EXPECT_EQ(world.particlesOutside(), 0);
}

class ParticleCounts : public ::testing::TestWithParam<const char*> {};

// 5. No particles, one, and as many as the case accepts, driven along x and along y (the
// spring then carries the bed's weight): each runs, none leaves the cavity, the energy balance
// closes; one more is refused. Along x the limit is the placement lattice's; along y a bed
// needs a diameter of room under the ceiling, which holds fewer (343 against 393).
TEST_P(ParticleCounts, NoneOneAndThePackingLimit) {
  FloatingPointTraps traps;
  const json base = with(table1(), {{"excitation.direction", GetParam()}});
  int capacity = latticeCapacity(base);
  EXPECT_NE(refusal(with(base, {{"particles.count", capacity + 1}})), "");
  while (capacity > 0 && !refusal(with(base, {{"particles.count", capacity}})).empty()) --capacity;
  EXPECT_EQ(capacity < latticeCapacity(base), std::string(GetParam()) == "vertical");

  for (const int count : {0, 1, capacity}) {
    SCOPED_TRACE(count);
    const Scene scene = resolveCase(with(base, {{"particles.count", count},
                                                    {"time.settle", 0.3},
                                                    {"time.duration", count == capacity ? 0.2 : 1.0},
                                                    {"time.window", 0.1}}),
                                    "hard.json")
                            .scene;
    if (count == capacity) {  // placed without overlap
      const ParticleStore placed = placeParticles(engineScene(scene));
      double closest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < placed.size(); ++i) {
        for (int j = i + 1; j < placed.size(); ++j) {
          closest = std::min(closest, (placed.position.col(i) - placed.position.col(j)).norm());
        }
      }
      EXPECT_GE(closest, 2.0 * scene.species[0].radius);
    }
    const RunResult r = runSimulation(scene);
    record("max_overlap_ratio_" + std::to_string(count), r.maxOverlapRatio);
    record("balance_error_" + std::to_string(count), r.balance.relativeError);
    EXPECT_EQ(r.particleCount, count);
    EXPECT_EQ(r.particlesOutside, 0);
    EXPECT_TRUE(std::isfinite(r.rmsDisplacement));
    EXPECT_LT(r.balance.relativeError, 1e-3);
    EXPECT_LT(r.maxOverlapRatio, 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(Directions, ParticleCounts, ::testing::Values("horizontal", "vertical"));

// 10. Extreme but legal parameters: each runs with the energy balance closed and every
// particle inside (the issue allows a refusal with a reason; none of these needs one).
TEST(ExtremeParameters, RunWithTheBalanceClosedOrAreRefused) {
  const std::vector<json> cases = {
      {{"contact.friction", 10.0}},
      {{"contact.restitution", 0.1}},
      {{"contact.restitution", 1.0}},
      // Light spheres make short contacts and a short automatic step: 50 of them, not 200.
      {{"particles.material", {{"density", 10.0}, {"youngs_modulus", 3.2e9}, {"poisson_ratio", 0.35}}},
       {"particles.count", 50}},
      {{"particles.material", "lead"}, {"particles.mass_ratio", 0.5}},
  };
  for (const json& settings : cases) {
    SCOPED_TRACE(settings.dump());
    json document = with(table1(), settings);
    document = with(document, {{"time.settle", 0.2}, {"time.duration", 0.5}, {"time.window", 0.2},
                               {"time.step", "auto"}});
    ASSERT_EQ(refusal(document), "");
    std::string name;  // a property name without quotes: "contact.friction=10"
    for (const auto& [path, value] : settings.items()) {
      name += (name.empty() ? "" : " ") + path + "=" +
              (value.is_string() ? value.get<std::string>() : std::string(value.is_object() ? "custom" : value.dump()));
    }
    FloatingPointTraps traps;
    const RunResult r = runSimulation(resolveCase(document, "hard.json").scene);
    ::testing::Test::RecordProperty(
        name, "ran: balance " + formatValue(r.balance.relativeError, 3) + ", overlap " +
                  formatValue(r.maxOverlapRatio, 3) + ", " + std::to_string(r.particleCount) +
                  " particles, step " + formatValue(r.timeStep, 3) + " s, " +
                  formatValue(r.wallSeconds, 3) + " s wall");
    EXPECT_EQ(r.particlesOutside, 0);
    EXPECT_LT(r.maxOverlapRatio, 0.05);
    EXPECT_LT(r.balance.relativeError, 1e-3);
    EXPECT_TRUE(std::isfinite(r.rmsDisplacement));
  }
}

}  // namespace
}  // namespace granudamp

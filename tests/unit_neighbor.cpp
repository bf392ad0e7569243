// The neighbour list against brute force, and the initial placement.
#include <limits>
#include <gtest/gtest.h>

#include <set>

#include "contact_stage.hpp"
#include "neighbor_list.hpp"
#include "placement.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

// Mixed sizes (r = 3.0 and 6.5 mm) at random positions: every pair within contact distance
// plus skin is in the list, and nothing farther.
TEST(NeighborList, MatchesBruteForceWithMixedSizes) {
  Scene scene;
  scene.cavity = CavityGeometry{0.08, 0.05, 0.04, testing::acrylic()};
  scene.species = {Species{0.003, testing::acrylic(), 60}, Species{0.0065, testing::acrylic(), 8}};
  Scene roomy = scene;  // place in a big box only to size and fill the store
  roomy.cavity = CavityGeometry{0.3, 0.3, 0.3, testing::acrylic()};
  ParticleStore p = placeParticles(roomy);
  std::uint64_t state = 7;
  const auto uniform = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const double cavityX = 0.013;  // the grid follows the cavity
  for (int i = 0; i < p.size(); ++i) {
    p.position.col(i) = Vec3(cavityX + 0.08 * uniform(), 0.05 * uniform(), 0.04 * uniform());
  }
  const double skin = 0.2 * 0.0065;
  NeighborList list;
  list.configure(scene.cavity, 0.0065, skin);
  list.rebuild(p, cavityX);
  std::set<std::pair<int, int>> listed;
  for (int i = 0; i < p.size(); ++i) {
    for (int k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      EXPECT_GT(list.neighbors[k], i);
      listed.insert({i, list.neighbors[k]});
    }
  }
  std::set<std::pair<int, int>> expected;
  for (int i = 0; i < p.size(); ++i) {
    for (int j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if ((p.position.col(i) - p.position.col(j)).norm() < reach) expected.insert({i, j});
    }
  }
  EXPECT_GT(expected.size(), 20u);
  EXPECT_EQ(listed, expected);
}

// The rebuild test the step's first pass makes as it drifts the particles (at rest here, so
// the pass moves nothing), for every instruction set's pass.
TEST(NeighborList, RebuildsOnlyAfterHalfTheSkin) {
  Scene scene = testing::isolatedScene(4);
  ParticleStore p = placeParticles(scene);
  NeighborList list;
  list.configure(scene.cavity, 0.003, 0.001);
  list.rebuild(p, 0.0);
  const AdvanceParticles advance =
      stageKernels(AnyContactModel{ContactModel<true, TangentialModel::Mindlin>{}}).advance;
  const auto moved = [&](double cavityX) {
    const ParticleAdvance pass{p.force.data(),    p.torque.data(),
                               p.invMass.data(),  p.invInertia.data(),
                               p.velocity.data(), p.angularVelocity.data(),
                               p.position.data(), list.positionAtBuild().data(),
                               cavityX - list.cavityXAtBuild(), list.rebuildLimit(),
                               1e-6,              2e-6};
    return advance(pass, 0, p.size());
  };
  EXPECT_FALSE(list.stale(p.position));
  p.position(0, 2) += 0.00049;
  EXPECT_FALSE(moved(0.0));
  p.position(0, 2) += 0.00002;
  EXPECT_TRUE(moved(0.0));
  // Everything moving with the cavity changes no distance.
  p.position(0, 2) -= 0.00051;
  p.position.row(0).array() += 0.01;
  EXPECT_TRUE(moved(0.0));
  EXPECT_FALSE(moved(0.01 - 0.0002));
  // Renumbered: stale until rebuilt.
  std::vector<int> identity(static_cast<std::size_t>(p.size()));
  for (int i = 0; i < p.size(); ++i) identity[static_cast<std::size_t>(i)] = i;
  list.renumber(identity);
  EXPECT_TRUE(list.stale(p.position));
}

// A full close-packed lattice: no overlap, all inside, seeded; and Figure 8's largest
// spheres (20 of r = 6.5 mm at lambda = 0.092) fit the 58 mm cavity.
TEST(Placement, NoOverlapInsideTheCavityAndSeeded) {
  Scene scene;
  scene.species = {Species{0.003, testing::acrylic(), 393}};
  const ParticleStore p = placeParticles(scene);
  for (int i = 0; i < p.size(); ++i) {
    const Vec3 x = p.position.col(i);
    EXPECT_GT(x.minCoeff(), 0.003);
    EXPECT_LT(x.x(), scene.cavity.length - 0.003);
    EXPECT_LT(x.y(), scene.cavity.height - 0.003);
    EXPECT_LT(x.z(), scene.cavity.width - 0.003);
    for (int j = i + 1; j < p.size(); ++j) {
      EXPECT_GT((x - p.position.col(j)).norm(), 0.006);
    }
  }
  scene.seed = 2;
  EXPECT_NE(placeParticles(scene).position, p.position);
  EXPECT_EQ(placementCapacity(scene.cavity, 0.003), 393);
  scene.species[0].count = 394;
  EXPECT_THROW(placeParticles(scene), std::invalid_argument);
  EXPECT_GE(placementCapacity(scene.cavity, 0.0065), 20);
}

// The capacity is counted, not enumerated: it matches the sites placement makes (capacity
// particles fit, one more does not) on cavities whose sides are not whole numbers of rows, and
// a cavity a hundred thousand radii wide is counted at once and saturates instead of
// overflowing (the fuzzer found the enumeration taking minutes and gigabytes).
TEST(Placement, CapacityIsCountedAndSaturates) {
  Scene scene = testing::table1Scene(1);
  for (const double length : {0.0331, 0.0617, 0.1}) {
    scene.cavity.length = length;
    scene.cavity.width = 0.8 * length;
    scene.species[0].count = placementCapacity(scene.cavity, 0.003);
    EXPECT_NO_THROW(placeParticles(scene)) << length;
    ++scene.species[0].count;
    EXPECT_THROW(placeParticles(scene), std::invalid_argument) << length;
  }
  const CavityGeometry huge{1.0, 1.0, 1.0};
  EXPECT_EQ(placementCapacity(huge, 1e-5), std::numeric_limits<int>::max());
}

}  // namespace
}  // namespace granudamp

namespace granudamp {
namespace {

// Renumbering in cell order keeps every contact and its history: the forces and torques of
// each particle (by placement id) agree with the unsorted world to rounding, and so do the
// motions that follow. A tangential spring kept with the wrong orientation would change the
// friction forces at first order.
TEST(NeighborList, SortingByCellKeepsContactsAndTheirHistory) {
  Scene scene = testing::table1Scene(600);
  scene.cavity.length = 0.12;
  scene.cavity.width = 0.06;
  scene.sortInterval = 0;
  World unsorted(scene, placeParticles(scene));
  for (int s = 0; s < 15'000; ++s) unsorted.step();  // 30 ms: the bottom layers land
  ASSERT_GT(unsorted.energyState().tangentialElastic, 0.0);
  World sorted = unsorted;
  sorted.sortByCell();
  const ParticleStore& a = unsorted.particles();
  const ParticleStore& b = sorted.particles();
  ASSERT_NE(a.id, b.id);  // the order changed
  const auto compareById = [&](double forceTolerance, double positionTolerance) {
    std::vector<int> slot(a.size());
    for (int k = 0; k < b.size(); ++k) slot[b.id[k]] = k;
    for (int i = 0; i < a.size(); ++i) {
      const int k = slot[a.id[i]];
      ASSERT_LT((a.force.col(i) - b.force.col(k)).norm(), forceTolerance) << "particle " << a.id[i];
      ASSERT_LT((a.torque.col(i) - b.torque.col(k)).norm(), forceTolerance * 3e-3);
      ASSERT_LE((a.position.col(i) - b.position.col(k)).norm(), positionTolerance);
    }
  };
  const double weight = a.mass[0] * 9.81;
  unsorted.refreshForces();
  sorted.refreshForces();
  compareById(1e-9 * weight, 0.0);
  EXPECT_NEAR(sorted.energyState().tangentialElastic, unsorted.energyState().tangentialElastic,
              1e-12 * unsorted.energyState().tangentialElastic);
  for (int s = 0; s < 1000; ++s) {
    unsorted.step();
    sorted.step();
  }
  compareById(1e-6 * weight, 1e-12);
}

}  // namespace
}  // namespace granudamp

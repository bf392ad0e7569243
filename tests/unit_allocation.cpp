// The step allocates nothing once the neighbour list has grown to its working size: a global
// operator new that counts calls while a flag is up.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "scene_builders.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace granudamp {
namespace {

// A bed settled, then excited: 20,000 steps of it (neighbour rebuilds included) without one
// allocation. The list reaches its working size while it settles.
void expectNoAllocationOnceSettled(const Scene& scene) {
  World world(scene, placeParticles(scene));
  for (int s = 0; s < 100'000; ++s) world.step();
  world.setDrive(CavityDrive::Coupled);
  for (int s = 0; s < 20'000; ++s) world.step();
  const long rebuildsBefore = world.neighborRebuilds();
  allocations = 0;
  counting = true;
  ::operator delete(::operator new(16));  // the hook counts (a direct call is never elided)
  ASSERT_EQ(allocations.exchange(0), 1);
  for (int s = 0; s < 20'000; ++s) world.step();
  counting = false;
  EXPECT_GT(world.neighborRebuilds(), rebuildsBefore);  // the rebuild path was exercised
  EXPECT_EQ(allocations.load(), 0);
}

TEST(Allocation, TheStepAllocatesNothing) { expectNoAllocationOnceSettled(testing::table1Scene(200)); }

// A bed large enough to be renumbered, at every rebuild: sorting reuses its buffers.
TEST(Allocation, SortingByCellAllocatesNothing) {
  Scene scene = testing::table1Scene(600);
  scene.cavity.length = 0.12;
  scene.cavity.width = 0.06;
  scene.primary.mass *= 3.0;
  scene.sortInterval = 1;
  expectNoAllocationOnceSettled(scene);
}

}  // namespace
}  // namespace granudamp

// The step allocates nothing once the neighbour list has grown to its working size. malloc
// itself is replaced here (glibc allows it), so both operator new and Eigen's allocations
// (which call malloc) are counted while a flag is up.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "scene_builders.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void __libc_free(void*);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
}
}  // namespace

extern "C" void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
extern "C" void free(void* p) { __libc_free(p); }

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
  ::operator delete(::operator new(16));  // the hooks count (a direct call is never elided)
  Eigen::VectorXd* temporary = new Eigen::VectorXd(8);  // operator new + Eigen's malloc
  delete temporary;
  ASSERT_EQ(allocations.exchange(0), 3);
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

// Whole-step throughput for the Table-1 scene (base mode, L = 58 mm, a = 1 mm, f = 11.2 Hz):
// particle-steps per second, reported by Google Benchmark as items_per_second. The scaling
// benchmark keeps the bed's depth: N spheres in a cavity as high as Table 1's, its length and
// width sqrt(N / 200) times Table 1's, on a primary N / 200 times as heavy and stiff, so the
// cost per particle-step should not change with N (small boxes have more wall contacts).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "scene_builders.hpp"

namespace {

using namespace granudamp;

// A settled and then shaken bed, made once per particle count and copied for each run.
const World& shakenBed(int count, double frictionScale) {
  static std::map<std::pair<int, double>, std::unique_ptr<World>> cache;
  auto& slot = cache[{count, frictionScale}];
  if (!slot) {
    Scene scene = granudamp::testing::table1Scene(count);
    scene.contact.friction *= frictionScale;
    slot = std::make_unique<World>(scene, placeParticles(scene));
    slot->setDrive(CavityDrive::Held);
    for (int s = 0; s < 150'000; ++s) slot->step();  // 0.3 s settling
    slot->setDrive(CavityDrive::Coupled);
    for (int s = 0; s < 100'000; ++s) slot->step();  // 0.2 s shaking
  }
  return *slot;
}

void runSteps(benchmark::State& state, double frictionScale) {
  const int count = static_cast<int>(state.range(0));
  World world = shakenBed(count, frictionScale);
  for (auto _ : state) {
    world.step();
  }
  state.SetItemsProcessed(state.iterations() * count);
  state.counters["rebuilds"] = static_cast<double>(world.neighborRebuilds());
}

// A bed of N in the Table-1 cavity scaled in plan, placed, dropped for 0.04 s and shaken for
// 0.04 s: short enough to set up 20,000 particles, long enough that most contacts are formed.
// Second argument: scene.sortInterval (0: particles stay in placement order).
void BM_ScaledTroughStep(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const double scale = count / 200.0;
  Scene scene = granudamp::testing::table1Scene(count);
  scene.cavity.length *= std::sqrt(scale);
  scene.cavity.width *= std::sqrt(scale);
  scene.primary.mass *= scale;
  scene.primary.stiffness *= scale;
  scene.primary.damping *= scale;
  scene.sortInterval = static_cast<int>(state.range(1));
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  for (int s = 0; s < 20'000; ++s) world.step();
  world.setDrive(CavityDrive::Coupled);
  for (int s = 0; s < 20'000; ++s) world.step();
  const long rebuildsBefore = world.neighborRebuilds();
  const StageTimes before = world.stageTimes();
  for (auto _ : state) {
    world.step();
  }
  state.SetItemsProcessed(state.iterations() * count);
  // Where the time went (the stage timer's estimates): steps between neighbour rebuilds,
  // and the rebuilds' share.
  const StageTimes& after = world.stageTimes();
  const double total = after.total() - before.total();
  const long rebuilds = world.neighborRebuilds() - rebuildsBefore;
  state.counters["steps_per_rebuild"] =
      rebuilds > 0 ? static_cast<double>(state.iterations()) / static_cast<double>(rebuilds) : 0.0;
  state.counters["neighbor_share"] = (after.neighbor - before.neighbor) / total;
  state.counters["pair_share"] = (after.pairContacts - before.pairContacts) / total;
  // Contacts per particle at the end, and the time per contact evaluation (all stages).
  const double contacts = static_cast<double>(world.contactCount());
  state.counters["contacts_per_particle"] = contacts / count;
  state.counters["ns_per_contact"] =
      1e9 * total / static_cast<double>(state.iterations()) / std::max(contacts, 1.0);
}

void BM_Table1Step(benchmark::State& state) { runSteps(state, 1.0); }
void BM_Table1StepFrictionless(benchmark::State& state) { runSteps(state, 0.0); }

}  // namespace

BENCHMARK(BM_Table1Step)->Arg(200)->Arg(300)->MinTime(2.0);
BENCHMARK(BM_Table1StepFrictionless)->Arg(200)->MinTime(2.0);
BENCHMARK(BM_ScaledTroughStep)
    ->ArgNames({"N", "sort"})
    ->Args({20, 10})->Args({200, 10})->Args({2000, 0})->Args({2000, 10})
    ->Args({20000, 0})->Args({20000, 10})
    ->MinTime(2.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();

// Whole-step throughput for the Table-1 scene (base mode, L = 58 mm, a = 1 mm, f = 11.2 Hz):
// particle-steps per second, reported by Google Benchmark as items_per_second; and the
// scaling benchmark over like-for-like beds of 200 to 20,000 spheres.
#include <benchmark/benchmark.h>

#include <algorithm>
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

// Like-for-like beds of N: the side-by-side scene (bench/peers: Table 1's bed under
// prescribed shaking at a = 1 mm, 11.2 Hz, 0.5 g: a dense bed that sloshes but never
// fluidizes) with the cavity scaled in plan (length and width by sqrt(N / 200), the height
// kept), so every bed is as deep as Table 1's. Each is placed, settled with the cavity held
// (0.3 s, as the side-by-side run) and shaken (0.05 s) before the timed steps. Arguments: N,
// scene.sortInterval, the settling and shaking times (ms), the threads. 200,000 spheres are a
// short run (20 ms settling, 5 ms shaking, 2 threads: the bed is still landing).
// Counters: contacts a particle (mean over the timed steps, one in 256 counted: the beds'
// state, which should not change with N), the time a contact (all stages), the stages' shares.
void BM_ScaledBedStep(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const double scale = count / 200.0;
  Scene scene = granudamp::testing::table1Scene(count);
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.cavity.length *= std::sqrt(scale);
  scene.cavity.width *= std::sqrt(scale);
  scene.sortInterval = static_cast<int>(state.range(1));
  scene.threads = static_cast<int>(state.range(4));
  World world(scene, placeParticles(scene));
  const auto stepsOf = [&](long ms) { return std::lround(1e-3 * static_cast<double>(ms) / world.timeStep()); };
  world.setDrive(CavityDrive::Held);
  for (long s = 0; s < stepsOf(state.range(2)); ++s) world.step();
  world.setDrive(CavityDrive::Prescribed);
  for (long s = 0; s < stepsOf(state.range(3)); ++s) world.step();
  const long rebuildsBefore = world.neighborRebuilds();
  const StageTimes before = world.stageTimes();
  long steps = 0;
  double contacts = 0.0;
  long counted = 0;
  for (auto _ : state) {
    world.step();
    if ((++steps & 255) == 0) {
      contacts += static_cast<double>(world.contactCount());
      ++counted;
    }
  }
  if (counted == 0) {
    contacts = static_cast<double>(world.contactCount());
    counted = 1;
  }
  contacts /= static_cast<double>(counted);
  state.SetItemsProcessed(state.iterations() * count);
  const StageTimes& after = world.stageTimes();
  const double total = after.total() - before.total();
  const long rebuilds = world.neighborRebuilds() - rebuildsBefore;
  state.counters["steps_per_rebuild"] =
      rebuilds > 0 ? static_cast<double>(state.iterations()) / static_cast<double>(rebuilds) : 0.0;
  state.counters["neighbor_share"] = (after.neighbor - before.neighbor) / total;
  state.counters["pair_share"] = (after.pairContacts - before.pairContacts) / total;
  state.counters["wall_share"] = (after.wallContacts - before.wallContacts) / total;
  state.counters["contacts_per_particle"] = contacts / count;
  state.counters["ns_per_contact"] =
      1e9 * total / static_cast<double>(state.iterations()) / std::max(contacts, 1.0);
}

// One large bed on 1 and 2 threads (the same bits either way): the dense 20,000-sphere bed of
// BM_ScaledBedStep, settled once (0.1 s) and shaken 0.02 s, then copied for each run.
void BM_LargeBedThreads(benchmark::State& state) {
  static const World settled = [] {
    const int count = 20'000;
    Scene scene = granudamp::testing::table1Scene(count);
    scene.excitation.mode = ExcitationMode::Prescribed;
    scene.cavity.length *= 10.0;
    scene.cavity.width *= 10.0;
    World world(scene, placeParticles(scene));
    world.setDrive(CavityDrive::Held);
    for (int s = 0; s < 50'000; ++s) world.step();
    world.setDrive(CavityDrive::Prescribed);
    for (int s = 0; s < 10'000; ++s) world.step();
    return world;
  }();
  World world = settled;
  world.setThreads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    world.step();
  }
  state.SetItemsProcessed(state.iterations() * world.particles().size());
  state.counters["threads"] = world.threads();
}

void BM_Table1Step(benchmark::State& state) { runSteps(state, 1.0); }
void BM_Table1StepFrictionless(benchmark::State& state) { runSteps(state, 0.0); }

}  // namespace

BENCHMARK(BM_Table1Step)->Arg(200)->Arg(300)->MinTime(2.0);
BENCHMARK(BM_Table1StepFrictionless)->Arg(200)->MinTime(2.0);
BENCHMARK(BM_LargeBedThreads)->Arg(1)->Arg(2)->MinTime(3.0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScaledBedStep)
    ->ArgNames({"N", "sort", "settle_ms", "shake_ms", "threads"})
    ->Args({200, 10, 300, 50, 1})->Args({2000, 10, 300, 50, 1})->Args({20000, 10, 300, 50, 1})
    ->Args({200000, 10, 20, 5, 2})
    ->MinTime(2.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();

// Whole-step throughput for the Table-1 scene (base mode, L = 58 mm, a = 1 mm, f = 11.2 Hz):
// particle-steps per second, reported by Google Benchmark as items_per_second.
#include <benchmark/benchmark.h>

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

void BM_Table1Step(benchmark::State& state) { runSteps(state, 1.0); }
void BM_Table1StepFrictionless(benchmark::State& state) { runSteps(state, 0.0); }

}  // namespace

BENCHMARK(BM_Table1Step)->Arg(200)->Arg(300)->MinTime(2.0);
BENCHMARK(BM_Table1StepFrictionless)->Arg(200)->MinTime(2.0);
BENCHMARK_MAIN();

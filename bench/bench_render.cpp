// Frames per second for 300 particles at 1280x720 (4x MSAA with alpha-to-coverage): drawing
// with read-back, and PNG encoding, measured apart.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "frame_renderer.hpp"
#include "offscreen_context.hpp"
#include "render_builders.hpp"

namespace {

using namespace granudamp;

struct Bed {
  testing::Spheres spheres = testing::placedBed(300, true);
  FrameScene scene = spheres.scene();
  Bed() {
    scene.motionMin = -0.01;
    scene.motionMax = 0.01;
    scene.lines = {"t = 1.2345 s   phase 123 deg", "x = +1.23 mm   40 on the floor"};
    scene.colourBar = ColourBar{true, 0.0f, 1.0f, "speed rel. to cavity (m/s)"};
  }
};

OffscreenContext& context() {
  static const std::unique_ptr<OffscreenContext> c = OffscreenContext::create();
  return *c;
}

void BM_RenderFrame(benchmark::State& state) {
  context();
  const Bed bed;
  FrameRenderer renderer(1280, 720, static_cast<ViewChoice>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(bed.scene));
  state.SetItemsProcessed(state.iterations());  // frames per second
}

void BM_EncodePng(benchmark::State& state) {
  context();
  const Bed bed;
  FrameRenderer renderer(1280, 720, static_cast<ViewChoice>(state.range(0)));
  const Image image = renderer.render(bed.scene);
  const std::string path = (std::filesystem::temp_directory_path() / "granudamp-bench.png").string();
  for (auto _ : state) writePng(path, image);
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

// 0: perspective, 1: side, 2: top (ViewChoice order).
// Wall time: llvmpipe draws on its own threads.
BENCHMARK(BM_RenderFrame)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_EncodePng)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK_MAIN();

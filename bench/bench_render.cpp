// Frames per second for 300 particles at 1280x720 (4x MSAA with alpha-to-coverage): drawing
// with read-back, and PNG encoding, measured apart.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "frame_renderer.hpp"
#include "offscreen_context.hpp"
#include "placement.hpp"

namespace {

using namespace granudamp;

struct Bed {
  std::vector<float> positions, radii, colours, orientations;
  FrameScene scene;
  Bed() {
    Scene s;
    s.species = {Species{0.003, Material{1190.0, 3.2e9, 0.35}, 300}};
    const ParticleStore p = placeParticles(s);
    for (int i = 0; i < p.size(); ++i) {
      for (int a = 0; a < 3; ++a) positions.push_back(static_cast<float>(p.position(a, i)));
      radii.push_back(0.003f);
      const auto c = colourMap(static_cast<float>(i % 50) / 50.0f);
      colours.insert(colours.end(), c.begin(), c.end());
      orientations.insert(orientations.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
    scene.count = p.size();
    scene.positions = positions.data();
    scene.radii = radii.data();
    scene.colours = colours.data();
    scene.orientations = orientations.data();
    scene.length = 0.058;
    scene.height = 0.038;
    scene.width = 0.038;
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

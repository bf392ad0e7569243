#include "bench_service.hpp"

#include <filesystem>

#include "bench_report.hpp"
#include "output_directory.hpp"

namespace granudamp {

int runBenchInto(BenchOptions options) {
  const std::filesystem::path cases(casesDirectory());
  if (options.sceneCase.empty()) options.sceneCase = (cases / "bench_scene.json").string();
  if (options.responseStudy.empty()) {
    options.responseStudy = (cases / "bench_response.json").string();
  }
  const BenchPlan plan = planBench(options);
  prepareOutputDirectory(options.outDir);
  return reportBench(plan, runLadders(plan));
}

}  // namespace granudamp

// `granudamp bench --out DIR`: the speed-against-error report of the fidelity ladders.
#include <memory>

#include "bench_service.hpp"
#include "study_service.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace {

struct BenchArguments {
  BenchOptions bench;
  int jobs = 0;
};

}  // namespace

Verb addBenchVerb(CLI::App& app, const Ranks& ranks) {
  const auto a = std::make_shared<BenchArguments>();
  BenchOptions& options = a->bench;
  CLI::App* bench = app.add_subcommand("bench", "the speed-against-error report; writes DIR/bench.json");
  bench->add_option("--out", options.outDir, "output directory (finished runs there are reused)")->required();
  bench->add_option("--scene", options.sceneCase, "case of the scene ladder (default: cases/bench_scene.json)");
  bench->add_option("--response", options.responseStudy,
                    "study of the response ladder (default: cases/bench_response.json)");
  bench->add_flag("--quick", options.quick, "short runs on two seeds (a check, not a measurement)");
  addJobs(bench, a->jobs, "runs at once (default: all cores)");
  addOverrides(bench, options.overrides);
  return {bench, [a, &ranks] {
            BenchOptions resolved = a->bench;
            resolved.jobs = jobsOrDefault(ranks, a->jobs);
            return runBenchInto(resolved);
          }};
}

}  // namespace granudamp

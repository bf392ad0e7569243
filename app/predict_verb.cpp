// `granudamp predict CHARACTERIZATION_DIR STRUCTURE.json --out DIR`: a structure's frequency
// response predicted from a damper's characterization, in milliseconds.
#include <cstdio>
#include <memory>

#include "exit_codes.hpp"
#include "prediction_service.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace {

struct PredictArguments {
  std::string characterizationDir, structurePath, outDir, compareDir;
  std::vector<std::string> overrides;
};

int predictVerb(const PredictArguments& a) {
  const PredictionRecord record =
      predictInto(a.characterizationDir, a.structurePath, a.overrides, a.outDir, a.compareDir);
  const nlohmann::json& summary = record.report["summary"];
  std::printf("%zu points predicted in %.3g s from %s; wrote %s\n",
              summary["points"].get<std::size_t>(), summary["solve_seconds"].get<double>(),
              record.report["characterization"].get<std::string>().c_str(),
              record.reportPath.c_str());
  for (const auto& skipped : summary["skipped_curves"]) {
    std::printf("not predicted: %s\n", skipped.get<std::string>().c_str());
  }
  if (record.report.contains("comparison")) {
    for (const auto& c : record.report["comparison"]["curves"]) {
      std::printf("'%s' against the coupled study: worst difference %+.1f%%, peak %.2f Hz "
                  "(coupled %.2f Hz), peak r.m.s. %+.1f%%\n",
                  c["curve"].get<std::string>().c_str(),
                  100.0 * c["worst_relative_difference"].get<double>(),
                  c["predicted_peak_frequency"].get<double>(),
                  c["coupled_peak_frequency"].get<double>(),
                  100.0 * c["peak_relative_difference"].get<double>());
    }
  }
  return kExitSuccess;
}

}  // namespace

Verb addPredictVerb(CLI::App& app) {
  const auto a = std::make_shared<PredictArguments>();
  CLI::App* verb = app.add_subcommand(
      "predict", "predict a structure's frequency response from a damper's characterization");
  verb->add_option("CHARACTERIZATION_DIR", a->characterizationDir,
                   "the --out folder of a characterization study")
      ->required();
  verb->add_option("STRUCTURE", a->structurePath,
                   "a frequency_response study of the structure (JSON)")
      ->required();
  verb->add_option("--out", a->outDir, "folder for report.json and the plot")->required();
  verb->add_option("--compare", a->compareDir,
                   "the --out folder of the coupled study of the same structure: both on one plot");
  addOverrides(verb, a->overrides);
  return {verb, [a] { return predictVerb(*a); }};
}

}  // namespace granudamp

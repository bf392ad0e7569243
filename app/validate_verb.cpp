// `granudamp validate FILE`: a case, study or design checked and printed with its defaults.
#include <filesystem>
#include <iostream>
#include <memory>

#include "design_plan.hpp"
#include "exit_codes.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace {

struct ValidateArguments {
  std::string casePath;
  std::vector<std::string> overrides;
};

int validate(const std::string& casePath, const std::vector<std::string>& overrides) {
  const nlohmann::json document = readJsonFile(casePath);
  if (isDesignDocument(document)) {
    const DesignPlan plan = loadDesign(casePath, overrides);
    std::cout << plan.resolved.dump(2) << "\n";
    std::cerr << casePath << ": valid design of " << plan.axes.size() << " variables\n";
    return kExitSuccess;
  }
  if (isStudyDocument(document)) {
    const StudyPlan plan =
        resolveStudy(document, casePath,
                     std::filesystem::path(casePath).parent_path().string(), overrides);
    std::cout << plan.resolved.dump(2) << "\n";
    std::cerr << casePath << ": valid study of " << plan.curves.size() << " curves\n";
    return kExitSuccess;
  }
  const LoadedCase loaded = loadCase(casePath, overrides);
  std::cout << loaded.resolved.dump(2) << "\n";
  std::cerr << casePath << ": valid; derived " << derivedToJson(loaded.derived).dump() << "\n";
  return kExitSuccess;
}

}  // namespace

Verb addValidateVerb(CLI::App& app) {
  const auto a = std::make_shared<ValidateArguments>();
  CLI::App* verb =
      app.add_subcommand("validate", "check a case or study and print it with defaults filled in");
  verb->add_option("CASE", a->casePath, "case or study file (JSON)")->required();
  addOverrides(verb, a->overrides);
  return {verb, [a] { return validate(a->casePath, a->overrides); }};
}

}  // namespace granudamp

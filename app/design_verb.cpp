// `granudamp design DESIGN --out DIR`: the best damper for a structure.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "design_service.hpp"
#include "exit_codes.hpp"
#include "output_directory.hpp"
#include "run_driver.hpp"
#include "stop_signals.hpp"
#include "study_service.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace {

struct DesignArguments {
  std::string designPath, outDir;
  std::vector<std::string> overrides;
  int jobs = 0;
};

void printStart(const DesignPlan& plan, const std::string& designPath, int jobs) {
  std::string budget;
  if (plan.budgetPoints > 0) budget = std::to_string(plan.budgetPoints) + " points";
  if (plan.budgetCoreSeconds > 0.0) {
    budget += (budget.empty() ? "" : " and ") + formatValue(plan.budgetCoreSeconds, 4) + " core-seconds";
  }
  std::cerr << "granudamp design " << std::filesystem::path(designPath).stem().string() << ": "
            << plan.axes.size() << " variables, budget " << budget << ", " << jobs << " jobs\n";
}

void printEvaluation(const DesignOutcome& soFar) {
  const DesignEvaluation& e = soFar.evaluations.back();
  std::fprintf(stderr, "design %zu: %s: peak %s m [%s, %s] at %.3f Hz (%d points, %d runs cached)\n",
               soFar.evaluations.size(), e.settings.dump().c_str(),
               formatValue(e.peak.rms.value, 4).c_str(), formatValue(e.peak.rms.low, 4).c_str(),
               formatValue(e.peak.rms.high, 4).c_str(), e.peak.frequency, e.points, e.reused);
}

int designVerb(const Ranks& ranks, const DesignArguments& a) {
  const StudyOptions options = studyOptions(ranks, a.outDir, a.jobs);
  const DesignPlan plan = loadDesign(a.designPath, a.overrides);
  prepareOutputDirectory(a.outDir);
  printStart(plan, a.designPath, options.jobs);
  DesignRecord design;
  try {
    design = runDesignInto(plan, options, printEvaluation);
  } catch (const RunStopped& e) {
    std::cerr << "granudamp: stopped by signal " << StopSignals::signal() << " (" << e.what()
              << "); " << (std::filesystem::path(a.outDir) / "design.json").string()
              << " holds the designs done, and the same command "
              << "resumes the search, its points in flight from their checkpoints\n";
    return exitCodeForSignal(StopSignals::signal());
  }
  const DesignOutcome& outcome = design.outcome;
  if (design.report.contains("best")) {
    std::printf("best of %zu designs: %s; %d points (%d runs simulated, %d cached); stopped: %s; "
                "wrote %s\n",
                outcome.evaluations.size(), design.report["best"].dump().c_str(), outcome.points,
                outcome.ran, outcome.reused, design.report["stopped"].get<std::string>().c_str(),
                design.reportPath.c_str());
  }
  for (const std::string& line : outcome.failures) std::cerr << "failed point: " << line << "\n";
  return outcome.failures.empty() ? kExitSuccess : kExitFailure;
}

}  // namespace

Verb addDesignVerb(CLI::App& app, const Ranks& ranks) {
  const auto a = std::make_shared<DesignArguments>();
  CLI::App* design = app.add_subcommand(
      "design", "the best damper for a structure, by Bayesian optimization; writes DIR/design.json");
  design->add_option("DESIGN", a->designPath, "design file (JSON, kind \"design\")")->required();
  addOverrides(design, a->overrides);
  design->add_option("--out", a->outDir, "output directory (finished points there are reused)")
      ->required();
  addJobs(design, a->jobs, "points of a design's peak search run at once (default: all cores)");
  return {design, [a, &ranks] { return designVerb(ranks, *a); }};
}

}  // namespace granudamp

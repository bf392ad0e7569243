// `granudamp reproduce FIGURE --out DIR`: figures of the paper, their findings and the page.
#include <cstdio>
#include <memory>

#include "output_directory.hpp"
#include "reproduction_service.hpp"
#include "study_service.hpp"
#include "verbs.hpp"

namespace granudamp {

namespace {

struct ReproduceArguments {
  std::string figure, outDir;
  std::vector<std::string> overrides;
  int jobs = 0;
};

int reproduceVerb(const Ranks& ranks, const ReproduceArguments& a) {
  const ReproductionPlan plan = loadReproduction(a.figure, a.overrides);
  prepareOutputDirectory(a.outDir);
  const FigureRunners runners{
      [&](const StudyPlan& study, const std::string& name, const std::string& dir) {
        return studyAndPrint(study, name, studyOptions(ranks, dir, a.jobs), plan.curveStyles);
      },
      [](const LoadedCase& run, const std::string& dir) {
        return runAndPrint(run, dir, false, false);
      }};
  const ReproductionRecord record = runReproduction(plan, a.outDir, runners);
  for (const ClaimCheck& c : record.claims) {
    std::printf("%-7s %d. %s (Fig. %s): %s\n", verdictName(c.verdict), c.number,
                c.statement.c_str(), c.figures.c_str(), c.evidence.c_str());
  }
  std::printf("report: %s\n", record.page.c_str());
  return record.status;
}

}  // namespace

Verb addReproduceVerb(CLI::App& app, const Ranks& ranks) {
  const auto a = std::make_shared<ReproduceArguments>();
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "run a figure of the paper (or all) and write index.html");
  reproduce->add_option("FIGURE", a->figure, "fig3a ... fig9b, or all")->required();
  reproduce->add_option("--out", a->outDir, "output directory (finished points there are reused)")
      ->required();
  addJobs(reproduce, a->jobs, "points run at once (default: all cores)");
  addOverrides(reproduce, a->overrides);
  return {reproduce, [a, &ranks] { return reproduceVerb(ranks, *a); }};
}

}  // namespace granudamp

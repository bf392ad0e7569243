#include "reproduction_service.hpp"

#include <algorithm>
#include <filesystem>

#include "exit_codes.hpp"
#include "output_directory.hpp"
#include "stop_signals.hpp"

namespace granudamp {

namespace fs = std::filesystem;

namespace {

std::vector<const PaperFigure*> figuresNamed(const std::string& figure) {
  std::vector<const PaperFigure*> figures;
  for (const PaperFigure& f : paperFigures()) {
    if (figure == "all" || figure == f.name) figures.push_back(&f);
  }
  if (figures.empty()) {
    std::string names;
    for (const PaperFigure& f : paperFigures()) names += std::string(" ") + f.name;
    throw BadInput("reproduce: unknown figure '" + figure + "'; one of" + names + " or all");
  }
  return figures;
}

}  // namespace

ReproductionPlan loadReproduction(const std::string& figure,
                                  const std::vector<std::string>& overrides) {
  ReproductionPlan plan;
  plan.figures = figuresNamed(figure);
  std::vector<std::string> caseOverrides;
  for (const std::string& o : overrides) {
    if (!isStudyKey(o.substr(0, o.find('=')))) caseOverrides.push_back(o);
  }
  const auto file = [](const PaperFigure& f) {
    return (fs::path(casesDirectory()) / (std::string(f.name) + ".json")).string();
  };
  for (const PaperFigure* f : plan.figures) {
    if (f->study) {
      plan.studies.push_back(loadStudy(file(*f), overrides));
    } else {
      plan.runs.push_back(loadCase(file(*f), caseOverrides));
    }
  }
  std::vector<StudyPlan> page;
  for (const PaperFigure& f : paperFigures()) {
    if (f.study) page.push_back(loadStudy(file(f), overrides));
  }
  plan.curveStyles = curveStyles(page);
  return plan;
}

ReproductionRecord runReproduction(const ReproductionPlan& plan, const std::string& outDir,
                                   const FigureRunners& runners) {
  ReproductionRecord record;
  std::size_t nextStudy = 0, nextRun = 0;
  const StopSignals stop;
  for (const PaperFigure* f : plan.figures) {
    if (StopSignals::requested()) {
      record.status = exitCodeForSignal(StopSignals::signal());
      break;
    }
    const std::string dir = (fs::path(outDir) / f->name).string();
    prepareOutputDirectory(dir);
    const int result = f->study ? runners.study(plan.studies[nextStudy++], f->name, dir)
                                : runners.run(plan.runs[nextRun++], dir);
    record.status = std::max(record.status, result);
  }
  const ReproductionData data = readReproduction(outDir);
  record.claims = checkClaims(data);
  writeReproductionReport(outDir, data, record.claims);
  record.page = writeReproductionPage(outDir, data, record.claims);
  return record;
}

}  // namespace granudamp

#include "design_service.hpp"

#include <filesystem>

#include "design_page.hpp"
#include "design_report.hpp"
#include "file_io.hpp"
#include "stop_signals.hpp"

namespace granudamp {

DesignRecord runDesignInto(const DesignPlan& plan, const StudyOptions& options,
                           const std::function<void(const DesignOutcome&)>& afterEach) {
  DesignRecord design;
  design.reportPath = (std::filesystem::path(options.outDir) / "design.json").string();
  const auto write = [&](const DesignOutcome& outcome) {
    design.report = designReportJson(plan, outcome);
    writeFileAtomically(design.reportPath, design.report.dump(1) + "\n");
  };
  const StopSignals stop;
  design.outcome = runDesign(plan, options, [&](const DesignOutcome& soFar) {
    write(soFar);
    afterEach(soFar);
  });
  write(design.outcome);
  writeDesignPage(plan, design.outcome, design.report, options.outDir);
  return design;
}

}  // namespace granudamp

#pragma once
// The service of `granudamp reproduce`: figures of the paper, each a study or a run into
// DIR/NAME, then the findings checked and the page.
#include <functional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "claims.hpp"
#include "reproduction_page.hpp"
#include "study_plan.hpp"
#include "study_plots.hpp"

namespace granudamp {

// Every file a reproduction reads, loaded before anything is written.
struct ReproductionPlan {
  std::vector<const PaperFigure*> figures;
  std::vector<StudyPlan> studies;  // of the figures that are studies, in their order
  std::vector<LoadedCase> runs;    // of the others
  // The page's: every study figure's curves (those not run too), so that a label looks the
  // same in each figure it is in, whichever figures a reproduction runs.
  CurveStyles curveStyles;
};
// `figure`: a name of paperFigures() or "all" (BadInput otherwise). Study keys of the
// overrides (fidelity, steady_state...) go to the studies only; case keys to all.
ReproductionPlan loadReproduction(const std::string& figure,
                                  const std::vector<std::string>& overrides);

// How one figure runs into its directory (prepared): the exit code.
struct FigureRunners {
  std::function<int(const StudyPlan&, const std::string& name, const std::string& dir)> study;
  std::function<int(const LoadedCase&, const std::string& dir)> run;
};

struct ReproductionRecord {
  int status = 0;  // the worst figure's exit code, or 128 + the signal that stopped them
  std::vector<ClaimCheck> claims;
  std::string page;  // index.html's path
};

// The figures into outDir, in order, until a stop signal (the page says what is done; the
// rerun does the rest); then the findings and the page, from what outDir holds.
ReproductionRecord runReproduction(const ReproductionPlan& plan, const std::string& outDir,
                                   const FigureRunners& runners);

}  // namespace granudamp

#pragma once
// A design file's plan (read by loader/design_loader) and the search over it: each evaluation
// of a design is a peak study of one point (its peak r.m.s. over the frequency band, found by
// the peak search), run through the study runner so that its points land in the study cache:
// a killed design run resumes, and a rerun with a larger budget continues.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "design_loader.hpp"
#include "design_search.hpp"
#include "study_runner.hpp"

namespace granudamp {

// Reads and validates (every problem at once, CaseError): the design's own keys
// (readDesignFile), then the study keys through the first design's study. --set on a design
// variable fixes it; other paths are study or case keys, as for a study.
DesignPlan loadDesign(const std::string& path, const std::vector<std::string>& overrides);

// The design variables of x as case keys (a categorical level by its name), with the fixed.
nlohmann::json designSettings(const DesignPlan& plan, const std::vector<double>& x);

struct DesignEvaluation {
  std::vector<double> x;
  nlohmann::json settings;  // designSettings(plan, x)
  StudyPeak peak;  // the objective: the peak, or the band's r.m.s. at its largest point
  int points = 0, ran = 0, reused = 0;  // its points; the runs (starts) simulated and reused
  double coreSeconds = 0.0;  // its runs' wall times when they were simulated (cached or not)
  std::vector<StudyPointRecord> records;  // the peak search's points (the response around it)
};

struct DesignOutcome {
  std::vector<DesignEvaluation> evaluations;
  std::vector<Observation> observations;  // objective (m) and its standard error
  BestDesign best;
  bool converged = false;  // stopped on the expected improvement, not the budget
  int points = 0, ran = 0, reused = 0;
  double coreSeconds = 0.0;
  std::vector<std::string> failures;
  double wallSeconds = 0.0;
};

// The search; `afterEach` sees the outcome after every evaluation (design.json is written
// there, so a kill keeps what is finished).
DesignOutcome runDesign(const DesignPlan& plan, const StudyOptions& options,
                        const std::function<void(const DesignOutcome&)>& afterEach);

}  // namespace granudamp

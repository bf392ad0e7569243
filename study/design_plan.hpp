#pragma once
// Design files (JSON, `kind: "design"`) into a plan, and the search over it: each evaluation
// of a design is a peak study of one point (its peak r.m.s. over the frequency band, found by
// the peak search), run through the study runner so that its points land in the study cache:
// a killed design run resumes, and a rerun with a larger budget continues.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "design_search.hpp"
#include "study_runner.hpp"

namespace granudamp {

// What a design minimizes over the band: the peak r.m.s. (found by the peak search), or the
// r.m.s. over the whole band (bandRms of the band's points, no search).
enum class DesignObjective { Peak, BandRms };

struct DesignPlan {
  std::string source;  // the design file (for messages)
  std::string title;
  // The peak study of one design without its x and curves: base, set, frequency, fidelity,
  // steady_state, continuation (a design's search runs at one x, so it does not continue).
  nlohmann::json studyTemplate;
  std::string directory;  // the design file's folder (a relative base is relative to it)
  std::vector<std::string> studyOverrides;  // --set of study and case keys, for every design
  DesignObjective objective = DesignObjective::Peak;
  std::vector<DesignAxis> axes;
  std::vector<std::vector<std::string>> labels;  // a categorical axis's level names, by axis
  nlohmann::json fixed;    // design variables fixed by --set: key -> value
  // The budget over all evaluations, in simulated points and in core-seconds (each run's
  // wall time on its one core), cached or not; 0: no limit of that kind, at least one is set.
  // A design runs only when one of the mean cost so far fits in what is left of both (the
  // first always runs).
  int budgetPoints = 0;
  double budgetCoreSeconds = 0.0;
  SearchSettings search;
  nlohmann::json resolved;  // the design file with defaults filled in
  nlohmann::json baseCase;  // the first design's base case, resolved (the primary system)
};

bool isDesignDocument(const nlohmann::json& document);

// Reads and validates (every problem at once, CaseError). --set on a design variable fixes
// it; other paths are study or case keys, as for a study.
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

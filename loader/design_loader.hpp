#pragma once
// Design files (JSON, `kind: "design"`) into a plan: the variables, the budget, the search's
// settings and the study each design runs, checked by the one Validator on design_schema
// (every problem at once, CaseError). The study keys are checked by the study of the first
// design (study/design_plan), which needs the search's first proposal.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granudamp {

// One design variable: a continuous range [low, high], or a list of levels (discrete). A
// categorical axis (a material) has levels that are only labels: designs differ or not.
struct DesignAxis {
  std::string key;  // dotted case key, e.g. "cavity.length"
  double low = 0.0, high = 0.0;
  std::vector<double> levels;  // non-empty: discrete
  bool categorical = false;

  bool discrete() const { return !levels.empty(); }
};

struct SearchSettings {
  int initialDesigns = 5;  // space-filling evaluations before the surrogate leads
  int budget = 30;         // evaluations in all
  int candidates = 512;    // continuous candidates a proposal (Halton), times the levels
  // Stop when the largest expected improvement is below this fraction of the best design's
  // standard error: the gain would not be seen through the noise.
  double stopFraction = 0.1;
};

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

// Reads and validates the design's own keys (every problem at once, CaseError); resolved is
// the file with --set's design keys, baseCase is left to the first design's study. --set on a
// design variable fixes it; other paths are study or case keys, kept for each design's study.
DesignPlan readDesignFile(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace granudamp

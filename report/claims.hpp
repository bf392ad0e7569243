#pragma once
// The paper's qualitative findings, each checked against our numbers and their intervals: PASS where the intervals separate the way the finding says, FAIL where they
// contradict it, UNDECIDED where they overlap (with the precision that would decide it), or
// "not run" when the figures it needs are missing. Each check reads finished studies'
// report.json documents (their curves typed, curve_series.hpp) and Figure 6's floor counts,
// so synthetic reports test it. The machinery is in claim_judging.hpp, the findings under
// findings/.
#include <map>
#include <span>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "interval.hpp"
#include "trajectory_file.hpp"

namespace granudamp {

enum class ClaimVerdict { Pass, Fail, Undecided, NotRun };

struct ClaimCheck {
  int number = 0;              // 1-7, as listed in docs/reproduce.md
  std::string figures;         // e.g. "3, 5"
  std::string statement;       // the paper's finding
  ClaimVerdict verdict = ClaimVerdict::NotRun;
  std::string evidence;        // the numbers behind the verdict
  double neededPrecision = 0.0;  // UNDECIDED: the relative half-width that would decide it
};

// Particles on the floor over a run's recorded frames (wholePeriodMean: the count swings with
// the phase, so only whole periods are independent samples of it), in a cavity `length` long.
struct FloorCount {
  Interval count;   // at kConfidence
  int periods = 0;  // whole periods recorded; fewer than 2: no interval
  double length = 0.0;  // m
};
FloorCount floorCount(std::span<const TrajectoryFrame> frames, double frequency, double length);

struct ReproductionData {
  std::map<std::string, nlohmann::json> studies;  // figure name ("fig7") -> report.json
  std::map<std::string, FloorCount> floorContacts;  // "fig6a" -> particles on the floor
};

// Thresholds a finding is judged by (docs/reproduce.md gives the reasons).
constexpr double kLittleInfluence = 0.10;  // claim 5: curves within 10% of their mean
constexpr double kMostLengths = 0.7;       // claim 2: ordered at 70% of the cavity lengths

std::vector<ClaimCheck> checkClaims(const ReproductionData& data);

const char* verdictName(ClaimVerdict v);  // "PASS", "FAIL", "UNDECIDED", "not run"

}  // namespace granudamp

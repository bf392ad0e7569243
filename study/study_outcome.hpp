#pragma once
// What a study measured, in the plan's order: each point with its starts pooled, each peak,
// the failures, the load of each rank and where the time went; and the orders the reports read
// them in.
#include <algorithm>
#include <string>
#include <vector>

#include "point_outcome.hpp"
#include "study_plan.hpp"

namespace granudamp {

struct StudyPointRecord {
  int curve = 0;
  SweepDirection direction = SweepDirection::Up;
  std::string role;  // "sweep", "coarse" or "refine"
  double x = 0.0, frequency = 0.0;
  int start = 0;     // a job's record: which start; the outcome's: 0, its starts pooled
  PointOutcome outcome;
  bool reused = false;
};

struct StudyPeak {  // peak studies: one per curve, direction and x
  int curve = 0;
  SweepDirection direction = SweepDirection::Up;
  double x = 0.0;
  bool found = false;  // false when a point of the search failed
  double frequency = 0.0;
  // Hz: where the peak may lie, every candidate held (see PeakSearchResult)
  double frequencyLow = 0.0, frequencyHigh = 0.0;
  Interval rms;  // m: the largest value and the hull of the candidates' intervals
  bool bracketed = false, converged = false, multistable = false;
  int evaluations = 0;
  int candidates = 1;  // points the intervals cannot tell from the maximum
  bool widened = false;  // some lie outside the search's last bracket
  double runnerUp = 1.0;  // the precision that would single the maximum out (PeakSearchResult)
};

struct RankLoad {  // what one process did, for the load balance
  int rank = 0;
  std::string host;
  int threads = 1, jobs = 0, points = 0;
  double busySeconds = 0.0;  // summed over its threads, time spent in jobs
};

// Where a study's time went, in core-seconds: the runs of the points run now (not reused)
// split as PointOutcome splits them, and the rest of the cores' time (the planning, the
// writes, the cores a job left idle).
struct StudyTimeSplit {
  double settle = 0.0, warmup = 0.0, measured = 0.0;
  double cores = 0.0;  // threads times the wall time, summed over ranks
  double other() const { return std::max(0.0, cores - settle - warmup - measured); }
};

struct StudyOutcome {
  std::vector<StudyPointRecord> points;  // in the plan's order, whatever the job count
  std::vector<StudyPeak> peaks;
  std::vector<std::string> failures;     // one line per failed point
  int ran = 0, reused = 0;
  double wallSeconds = 0.0;
  StudyTimeSplit time;
  std::vector<RankLoad> ranks;           // by rank; one entry without MPI
  int stoppedBy = 0;  // the signal that stopped the study before its end (points missing); 0: none
};

// This machine's name, for the report's load balance.
std::string hostName();

// The points of one curve and direction of a frequency response, in increasing x: its grid
// (a refined peak's probes are the peak's, not the curve's).
std::vector<const StudyPointRecord*> sortedPoints(const StudyOutcome& outcome, int curve,
                                                  SweepDirection direction);
// The peaks of one curve and direction in increasing x (a downward sweep finds them in
// decreasing x).
std::vector<StudyPeak> sortedPeaks(const StudyOutcome& outcome, int curve,
                                   SweepDirection direction);
// Peaks whose frequency interval the candidates widened beyond the search's last bracket.
int widenedPeaks(const StudyOutcome& outcome);

}  // namespace granudamp

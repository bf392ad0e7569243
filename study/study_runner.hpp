#pragma once
// Runs a study's points on a pool of threads, or over the ranks of an MPI job. Work is split
// into jobs that run in order inside: a continuation chain (a curve swept up or down), a peak
// search (coarse pass and refinement at one x), or a single point. Every finished point is
// written at once to DIR/points/KEY.json (and KEY.state, its end state for continuation),
// keyed by a hash of its resolved case, the steady-state settings, the point it continues
// from and the code version; a rerun reuses what is there and runs the rest.
#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "point_outcome.hpp"
#include "study_plan.hpp"

namespace granudamp {

class Ranks;

struct StudyOptions {
  std::string outDir;
  int jobs = 1;                  // threads (in each rank)
  const Ranks* ranks = nullptr;  // an MPI job of more than one rank: rank 0 runs the study
  bool progressBar = false;  // a terminal: redraw a bar; otherwise log one line per point
  long stopAfterRuns = 0;    // test hook: exit at once (like a kill) after this many runs
};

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
  double frequency = 0.0, rms = 0.0;
  // Hz and m: where the peak may lie, every candidate held (see PeakSearchResult)
  double frequencyLow = 0.0, frequencyHigh = 0.0;
  double rmsCiLow = 0.0, rmsCiHigh = 0.0;
  bool bracketed = false, converged = false, multistable = false;
  int evaluations = 0;
  int candidates = 1;  // points the intervals cannot tell from the maximum
  bool widened = false;  // some lie outside the search's last bracket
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

// A 16-hex-digit FNV-1a hash of a JSON value with the code version added (cache file names).
std::string contentKey(const nlohmann::json& identity);
// The starts a point pools: the study's, or one for a scene without particles, which is
// deterministic (any mode): more starts would repeat one run and narrow its interval falsely.
int independentStarts(const StudyPlan& plan, const LoadedCase& point);
// The steady-state settings one start runs with: with S starts pooled, each stops at
// precision * sqrt(S), so the pooled interval is about the precision asked for.
SteadyStateSettings perStartSettings(const SteadyStateSettings& study, int starts);
// A 16-hex-digit FNV-1a hash of everything a point's result depends on.
std::string pointKey(const nlohmann::json& resolvedCase, const SteadyStateSettings& settings,
                     const std::string& startKey);
// A hash of everything the points of a study depend on (ranks check that they read the same).
std::string studyFingerprint(const StudyPlan& plan);

// This machine's name, for the report's load balance.
std::string hostName();

// On rank 0 of an MPI job (options.ranks), the other ranks must be in runStudyWorker.
StudyOutcome runStudy(const StudyPlan& plan, const StudyOptions& options);

// The points of one curve and direction of a frequency response, in increasing x.
std::vector<const StudyPointRecord*> sortedPoints(const StudyOutcome& outcome, int curve,
                                                  SweepDirection direction);
// The peaks of one curve and direction in increasing x (a downward sweep finds them in
// decreasing x).
std::vector<StudyPeak> sortedPeaks(const StudyOutcome& outcome, int curve,
                                   SweepDirection direction);
// Peaks whose frequency interval the candidates widened beyond the search's last bracket.
int widenedPeaks(const StudyOutcome& outcome);

}  // namespace granudamp

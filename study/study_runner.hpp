#pragma once
// Runs a study's points on a pool of threads, or over the ranks of an MPI job. Work is split
// into jobs that run in order inside: a continuation chain (a curve swept up or down), a peak
// search (coarse pass and refinement at one x), or a single point. Every finished point is
// written at once to DIR/points/KEY.json (and KEY.state, its end state for continuation),
// keyed by a hash of its resolved case, the steady-state settings, the point it continues
// from and the code version; a rerun reuses what is there and runs the rest.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "point_keys.hpp"
#include "study_outcome.hpp"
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

// On rank 0 of an MPI job (options.ranks), the other ranks must be in runStudyWorker.
StudyOutcome runStudy(const StudyPlan& plan, const StudyOptions& options);

}  // namespace granudamp

#include "study_session.hpp"

#include <algorithm>

namespace granudamp {

namespace {

// Threads the jobs leave idle (a design's one peak search, a response of one curve) go to
// each search's starts; over MPI ranks rank 0's threads also serve the other ranks, and a
// search runs its starts in turn.
int startThreads(const StudyPlan& plan, const StudyOptions& options, std::size_t jobs) {
  if ((plan.kind != StudyKind::PeakOverFrequency && !plan.refinePeaks) || options.ranks) return 1;
  return std::max(1, options.jobs / std::max(1, static_cast<int>(jobs)));
}

}  // namespace

StudySession::StudySession(const StudyPlan& plan, const StudyOptions& options)
    : plan_(plan),
      begin_(std::chrono::steady_clock::now()),
      jobs_(planJobs(plan)),
      order_(jobOrder(jobs_)),
      progress_(expectedRuns(plan), options.progressBar),
      store_(options.outDir, progress_),
      execution_(plan, store_, options.stopAfterRuns, startThreads(plan, options, jobs_.size())) {
  execution_.stopOn(&StopSignals::requested());
}

StudySession::~StudySession() {
  if (!finished_) progress_.finish();
}

StudyOutcome StudySession::finish(std::vector<JobResult> results, std::vector<RankLoad> ranks) {
  progress_.finish();
  finished_ = true;
  const bool stopped = std::any_of(results.begin(), results.end(),
                                   [](const JobResult& r) { return r.stopped; });
  StudyOutcome outcome = assembleOutcome(plan_, std::move(results), store_, std::move(ranks), begin_);
  if (stopped) outcome.stoppedBy = StopSignals::signal();
  return outcome;
}

}  // namespace granudamp

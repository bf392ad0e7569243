#pragma once
// What a study's run sets up, whoever runs its jobs: the threads of one process
// (study_runner.cpp) or rank 0 of an MPI job (study_ranks_mpi.cpp). The jobs in the order they
// are handed out, the progress log, DIR/points, and SIGTERM and SIGINT heard while it lives:
// points in flight then checkpoint and stop, no new point starts, and the outcome says which
// signal stopped the study (StudyOutcome::stoppedBy), the report then holding the points done.
#include <chrono>
#include <vector>

#include "progress.hpp"
#include "stop_signals.hpp"
#include "study_jobs.hpp"

namespace granudamp {

class StudySession {
 public:
  StudySession(const StudyPlan& plan, const StudyOptions& options);
  ~StudySession();  // the progress log closed, also when the study throws
  StudySession(const StudySession&) = delete;
  StudySession& operator=(const StudySession&) = delete;

  const std::vector<Job>& jobs() const { return jobs_; }
  const std::vector<int>& order() const { return order_; }  // costliest first
  DirectoryStore& store() { return store_; }
  StudyExecution& execution() { return execution_; }

  // The jobs' results (in job order) put together, each rank's load from `ranks` (rank, host
  // and threads filled in); stoppedBy set when a job stopped.
  StudyOutcome finish(std::vector<JobResult> results, std::vector<RankLoad> ranks);

 private:
  const StudyPlan& plan_;
  std::chrono::steady_clock::time_point begin_;
  std::vector<Job> jobs_;
  std::vector<int> order_;
  Progress progress_;
  DirectoryStore store_;
  StudyExecution execution_;
  StopSignals signals_;
  bool finished_ = false;
};

}  // namespace granudamp

#pragma once
// The parts of a study run shared by the threads of one process (study_runner.cpp) and the
// ranks of an MPI job (study_ranks_mpi.cpp): the jobs, where finished points are kept, and the
// outcome put together in the plan's order whoever ran what.
#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "progress.hpp"
#include "record_cache.hpp"
#include "study_runner.hpp"

namespace granudamp {

// Points that run in order: a continuation chain (a curve swept up or down), a peak search
// (coarse pass and refinement at one x), or a single point.
struct Job {
  int curve = 0;
  SweepDirection direction = SweepDirection::Up;
  std::vector<double> xs;  // frequency response: frequencies in run order; peak: one x
  double cost = 0.0;       // for scheduling only: particles times points
  int start = 0;           // frequency response: which start; a peak search runs them all
};

struct JobResult {
  std::vector<StudyPointRecord> points;  // stopped: those finished before the stop
  std::vector<StudyPeak> peaks;  // a peak search's one peak
  double busySeconds = 0.0;
  int rank = 0;                  // which rank ran it
  bool stopped = false;          // by a stop signal, before the job was done
};

// Where finished points are kept, and who hears of each point: DIR/points here, or rank 0
// for the other ranks of an MPI job. Thread-safe.
class PointStore {
 public:
  virtual ~PointStore() = default;
  // A finished point, when its file and its end state are there and complete.
  virtual std::optional<PointOutcome> finished(const std::string& key) = 0;
  // A finished point's end state; throws std::runtime_error when it is missing or unreadable.
  virtual std::vector<unsigned char> endState(const std::string& key) = 0;
  // A point is done (run or reused): a new successful point is kept, and logged.
  virtual void done(const std::string& key, const PointOutcome& outcome,
                    const std::vector<unsigned char>* endState, const std::string& description,
                    bool reused) = 0;
  // Where a point's run keeps its checkpoints while in flight; nullopt: nowhere (a rank of an
  // MPI job other than 0: its points in flight start again).
  virtual std::optional<std::string> checkpointPath(const std::string&) const {
    return std::nullopt;
  }
};

// DIR/points/KEY.json and KEY.state, and the progress log.
class DirectoryStore final : public PointStore {
 public:
  DirectoryStore(const std::string& outDir, Progress& progress);
  std::optional<PointOutcome> finished(const std::string& key) override;
  std::vector<unsigned char> endState(const std::string& key) override;
  void done(const std::string& key, const PointOutcome& outcome,
            const std::vector<unsigned char>* endState, const std::string& description,
            bool reused) override;
  std::optional<std::string> checkpointPath(const std::string& key) const override {
    return points_.checkpointPath(key).string();
  }
  int ran() const { return ran_; }
  int reused() const { return reused_; }

 private:
  RecordCache points_;
  Progress& progress_;
  std::atomic<int> ran_{0}, reused_{0};
};

// Runs jobs' points through a store; one per process, shared by its threads.
class StudyExecution {
 public:
  // stopAfterRuns > 0: the test hook, ending the process abruptly after that many runs here.
  // startThreads: threads a peak search runs its starts on.
  StudyExecution(const StudyPlan& plan, PointStore& store, long stopAfterRuns,
                 int startThreads = 1);
  JobResult runJob(const Job& job);
  // Once `stop` is set, points in flight checkpoint and stop, no new point starts, and each
  // job returns what is done (JobResult::stopped).
  void stopOn(const std::atomic<bool>* stop) { stop_ = stop; }

 private:
  struct ChainLink;
  // Runs one start of a point, or reuses it; nullopt: a start after the first of a scene
  // without particles, which is deterministic and needs one.
  std::optional<ChainLink> evaluate(StudyPointRecord& record, ChainLink start);
  JobResult runSweep(const Job& job);
  JobResult runPeakSearch(const Job& job);
  std::string describe(const StudyPointRecord& r) const;

  const StudyPlan& plan_;
  PointStore& store_;
  long stopAfterRuns_;
  int startThreads_;
  std::atomic<long> ranHere_{0};
  const std::atomic<bool>* stop_ = nullptr;
};

std::vector<Job> planJobs(const StudyPlan& plan);
// Job indices, costliest first, so that the last jobs to finish are short ones.
std::vector<int> jobOrder(const std::vector<Job>& jobs);
// Runs expected (a point of S starts is S runs, S judged by the curve's first point; peak
// searches may take a few more or fewer),
// for the progress log.
int expectedRuns(const StudyPlan& plan);
// The jobs' results in job order, which is the plan's order, the starts of each point pooled
// into one record; failed points listed; each rank's load (ranks: rank, host and threads
// filled in) summed from the jobs it ran.
StudyOutcome assembleOutcome(const StudyPlan& plan, std::vector<JobResult> results,
                             const DirectoryStore& store, std::vector<RankLoad> ranks,
                             std::chrono::steady_clock::time_point begin);

}  // namespace granudamp

#pragma once
// Studies over the ranks of an MPI job (mpirun, mpiexec, srun). Rank 0 keeps DIR/points and
// writes the report; it hands out jobs one at a time, costliest first, to whichever thread of
// whichever rank asks (its own threads too), so that ranks that drew cheap jobs come back for
// more. Every point a rank finishes goes to rank 0 at once and is written there: a killed job
// loses nothing finished and resumes on any number of ranks, and no rank needs to see rank
// 0's disk. Every rank reads the study itself; rank 0 checks that they all read the same.
//
// A build without MPI (GRANUDAMP_MPI=OFF) has the same interface with one rank, and refuses
// to start under a launcher that asks for more than one.
#include <string>

#include "study_runner.hpp"

namespace granudamp {

struct StartAgreement {
  int code = 0;                // 0: every rank is ready; otherwise the highest code of one that is not
  bool primaryFailed = false;  // rank 0 is among those not ready (and says why)
};

class Ranks {
 public:
  // Joins the MPI job when an MPI launcher started this process; otherwise one rank.
  Ranks(int& argc, char**& argv);
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool primary() const { return rank_ == 0; }
  // Threads per rank when --jobs is not given: the cores this process may use, shared with
  // the ranks of its node that may use the same cores.
  int defaultThreads() const { return threads_; }

  // Collective, before any rank waits on another: every rank's startup code (0: ready) and
  // the fingerprint of the study it read (studyFingerprint), checked against rank 0's; a rank
  // whose study differs says so and counts as not ready (code 2).
  StartAgreement agreeToStart(int code, const std::string& fingerprint) const;
  // Collective: rank 0's value (its exit code, whether it could prepare --out), for every rank.
  int fromPrimary(int value) const;
  // Ends every rank of the job at once (a rank that cannot go on must not leave the others
  // waiting for it).
  [[noreturn]] void abortAll(int code) const;

 private:
  int rank_ = 0, size_ = 1, threads_ = 1;
  bool joined_ = false;
};

// Rank 0 of a job of more than one rank (runStudy calls it).
StudyOutcome runStudyOverRanks(const StudyPlan& plan, const StudyOptions& options);
// The other ranks: run the jobs rank 0 hands out until there are none left.
void runStudyWorker(const StudyPlan& plan, const StudyOptions& options);

}  // namespace granudamp

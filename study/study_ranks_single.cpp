// The one-rank Ranks of a build without MPI (GRANUDAMP_MPI=OFF): CMake builds this file
// instead of study_ranks_mpi.cpp.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "launch_environment.hpp"
#include "study_ranks.hpp"

namespace granudamp {

Ranks::Ranks(int&, char**&) : threads_(usableCores()) {
  if (announcedRanks() > 1) {
    throw std::runtime_error(
        "this granudamp was built without MPI, but an MPI launcher started it on " +
        std::to_string(announcedRanks()) +
        " ranks; install libopenmpi-dev and rebuild (cmake -DGRANUDAMP_MPI=ON), or run it "
        "without mpirun/srun (it runs the points on threads)");
  }
}
Ranks::~Ranks() = default;
// With one rank these are never reached (the callers check size() first); they keep the
// interface whole.
StartAgreement Ranks::agreeToStart(int code, const std::string&) const {
  return {code, code != 0};
}
int Ranks::fromPrimary(int value) const { return value; }
void Ranks::abortAll(int code) const { std::exit(code); }

StudyOutcome runStudyOverRanks(const StudyPlan&, const StudyOptions&) {
  throw std::logic_error("runStudyOverRanks: this build has no MPI");
}
void runStudyWorker(const StudyPlan&, const StudyOptions&) {
  throw std::logic_error("runStudyWorker: this build has no MPI");
}

}  // namespace granudamp

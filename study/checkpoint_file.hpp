#pragma once
// Checkpoint files (DIR/checkpoint.bin of `run`, DIR/points/KEY.checkpoint of a study): a
// run's engine state with what it belongs to (the code that computes it, the resolved case)
// and where the run's own output files stood, written atomically, with a checksum.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "case_loader.hpp"

namespace granudamp {

// A checkpoint that cannot be resumed from (missing, damaged, another case or code version):
// bad input, its message naming the file and what to do.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckpointFile {
  std::string code;     // GRANUDAMP_CODE_VERSION of the writer
  std::string caseKey;  // what the run is: a digest of its resolved case (and start)
  nlohmann::json outputs = nlohmann::json::object();  // the run's output files at the time
  std::vector<unsigned char> runState;                // RunCheckpoints' state
};

// The code version this build writes and accepts.
std::string checkpointCode();

// The case's output.checkpoint.interval in whole steps (at least 1); 0: no checkpoints.
long checkpointIntervalSteps(const LoadedCase& loaded);

// Atomically (a reader never sees a half-written checkpoint); std::runtime_error naming the
// file when it cannot be written (a full disk).
void writeCheckpoint(const std::string& path, const CheckpointFile& file);
// A CheckpointError when the file is missing, damaged or of another format.
CheckpointFile readCheckpoint(const std::string& path);
// readCheckpoint, also refused (CheckpointError) when written by other code or for another
// case than `caseKey`.
CheckpointFile readCheckpointFor(const std::string& path, const std::string& caseKey);

}  // namespace granudamp

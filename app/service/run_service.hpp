#pragma once
// The service of `granudamp run` and granudamp.run: one case into a directory.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "simulation.hpp"
#include "trajectory_renderer.hpp"

namespace granudamp {

// The case at casePath with its overrides, on `threads` threads (0: every core from
// 4,000 particles, else one; any count gives the same results).
LoadedCase loadRunCase(const std::string& casePath, const std::vector<std::string>& overrides,
                       int threads);

struct RunRecord {
  RunResult result;
  nlohmann::json json;                  // result.json's content
  std::string resultPath;               // where it was written; empty: nowhere
  std::optional<RenderSummary> render;  // the frames, when the case asks for them
};
// A loaded case into outDir (prepared; empty: nowhere, and no trajectory): the run,
// result.json, and the trajectory and frames when the case asks for them; checkpoints in
// outDir/checkpoint.bin as it goes (removed at the end). resume: from that checkpoint
// (CheckpointError when there is none of this case and code). Throws RunStopped after a
// StopSignals' signal, the checkpoint written. Prints nothing.
RunRecord runCaseInto(const LoadedCase& loaded, const std::string& outDir, bool resume = false);

}  // namespace granudamp

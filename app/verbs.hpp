#pragma once
// The verbs of the command line, one function each, called once CLI11 has parsed the
// arguments. Each returns the exit code (shared/interface.md); bad input throws CaseError,
// TrajectoryError or BadInput before anything is written under --out.
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_ladders.hpp"
#include "case_loader.hpp"
#include "output_settings.hpp"
#include "simulation.hpp"
#include "study_plan.hpp"
#include "study_ranks.hpp"
#include "trajectory_renderer.hpp"

namespace granudamp {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Creates DIR if needed and proves it writable, before any work starts (BadInput if not).
void prepareOutputDirectory(const std::string& dir);

struct RunRecord {
  RunResult result;
  nlohmann::json json;                 // result.json's content
  std::string resultPath;              // where it was written; empty: nowhere
  std::optional<RenderSummary> render;  // the frames, when the case asks for them
};
// A loaded case into outDir (prepared; empty: nowhere, and no trajectory): the run,
// result.json, and the trajectory and frames when the case asks for them; checkpoints in
// outDir/checkpoint.bin as it goes (removed at the end). resume: from that checkpoint
// (CheckpointError when there is none of this case and code). Throws RunStopped after a
// StopSignals' signal, the checkpoint written. Prints nothing.
RunRecord runCaseInto(const LoadedCase& loaded, const std::string& outDir, bool resume = false);

// A loaded study into options.outDir (prepared): points, plots, report.json, points.csv, and
// a summary on stdout. With options.ranks, this is rank 0 of an MPI job whose other ranks run
// runStudyWorker. The exit code: 0, or 1 when a point failed or the plots could not be drawn.
int executeStudy(const StudyPlan& plan, const std::string& stem, const StudyOptions& options);

// strict: a run with warnings (result.json's) exits 1; resume: from DIR's checkpoint.
int runCommand(const std::string& casePath, const std::string& outDir,
               const std::vector<std::string>& overrides, int threads, bool strict,
               bool resume);
int validateCommand(const std::string& casePath, const std::vector<std::string>& overrides);
// jobs 0: the ranks' default threads.
int studyCommand(const Ranks& ranks, const std::string& studyPath, const std::string& outDir,
                 const std::vector<std::string>& overrides, int jobs);
int designCommand(const Ranks& ranks, const std::string& designPath, const std::string& outDir,
                  const std::vector<std::string>& overrides, int jobs);
int reproduceCommand(const Ranks& ranks, const std::string& figure, const std::string& outDir,
                     const std::vector<std::string>& overrides, int jobs);
int benchCommand(const Ranks& ranks, BenchOptions options, int jobs);
int renderCommand(const std::string& runDir, const std::string& outDir,
                  const RenderSettings& settings);

}  // namespace granudamp

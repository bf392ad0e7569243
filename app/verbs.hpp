#pragma once
// The verbs of the command line, one function each, called once CLI11 has parsed the
// arguments. Each returns the exit code (shared/interface.md); bad input throws CaseError,
// TrajectoryError or BadInput before anything is written under --out.
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_ladders.hpp"
#include "output_settings.hpp"
#include "study_ranks.hpp"

namespace granudamp {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int runCommand(const std::string& casePath, const std::string& outDir,
               const std::vector<std::string>& overrides, int threads);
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

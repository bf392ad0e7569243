#pragma once
// The verbs of the command line, a file each (app/VERB_verb.cpp): its CLI11 options, the
// service it calls (app/service/) and what it prints. A verb's run returns the exit code
// (exit_codes.hpp); bad input throws CaseError, TrajectoryError, CheckpointError or BadInput
// before anything is written under --out.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "study_plan.hpp"
#include "study_plots.hpp"
#include "study_ranks.hpp"
#include "trajectory_renderer.hpp"

namespace granudamp {

struct Verb {
  CLI::App* command;
  std::function<int()> run;  // once CLI11 has parsed the command line
  bool overRanks = false;    // runs over the ranks of an MPI job
};

Verb addRunVerb(CLI::App& app);
Verb addValidateVerb(CLI::App& app);
Verb addStudyVerb(CLI::App& app, const Ranks& ranks);
Verb addDesignVerb(CLI::App& app, const Ranks& ranks);
Verb addReproduceVerb(CLI::App& app, const Ranks& ranks);
Verb addBenchVerb(CLI::App& app, const Ranks& ranks);
Verb addRenderVerb(CLI::App& app);
Verb addPredictVerb(CLI::App& app);

// A run and a study into a prepared directory, printed as `run` and `study` print them
// (reproduce runs its figures so). strict: a run with warnings exits 1. styles: the study's
// curves' in its plots (curveStyles).
int runAndPrint(const LoadedCase& loaded, const std::string& outDir, bool strict, bool resume);
int studyAndPrint(const StudyPlan& plan, const std::string& stem, const StudyOptions& options,
                  const CurveStyles& styles);
// The frames written into dir, as `run` and `render` print them.
void printRenderSummary(const RenderSummary& summary, const std::string& dir);

// The options verbs share: --set PATH=VALUE, and --jobs.
void addOverrides(CLI::App* verb, std::vector<std::string>& overrides);
void addJobs(CLI::App* verb, int& jobs, const char* description);

}  // namespace granudamp

#pragma once
// A study over the ranks of an MPI job, from its start: every rank reads the study itself, and
// all agree that every rank is ready before any of them waits on another. Only then does rank
// 0 create --out, so nothing is written when any rank refuses the study.
#include <functional>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "study_plan.hpp"
#include "study_ranks.hpp"

namespace granudamp {

struct StudyStart {
  std::string studyPath;
  std::vector<std::string> overrides;  // --set PATH=VALUE
  StudyOptions options;                // ranks unset: rank 0's run gets them
  // Rank 0, once every rank is ready: creates options.outDir; throws when it cannot (bad input).
  std::function<void()> prepareOutput;
  // Rank 0: runs the study with options.ranks set and writes what it found; the exit code.
  std::function<int(const StudyPlan&, const StudyOptions&)> runPrimary;
};

// Called on every rank; returns the exit code all of them end with (rank 0's). The rank that
// says what went wrong rethrows its problem: rank 0, or another when the problem is its own.
int runStudyOnEveryRank(const Ranks& ranks, const StudyStart& start);

}  // namespace granudamp

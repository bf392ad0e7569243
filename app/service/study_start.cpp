#include "study_start.hpp"

#include <exception>
#include <iostream>
#include <optional>

#include "case_loader.hpp"

namespace granudamp {

namespace {

// Reads the study on this rank; `code` says how it failed (0: it did not).
std::optional<StudyPlan> loadOnThisRank(const StudyStart& start, std::exception_ptr& problem,
                                        int& code) {
  try {
    return loadStudy(start.studyPath, start.overrides);
  } catch (const CaseError&) {
    problem = std::current_exception();
    code = kExitBadInput;
  } catch (const std::exception&) {
    problem = std::current_exception();
    code = kExitFailure;
  }
  return std::nullopt;
}

// Rank 0 creates --out, and every rank learns whether it could: 0, or the exit code.
int agreeOnOutput(const Ranks& ranks, const StudyStart& start) {
  std::exception_ptr unusableOut;
  if (ranks.primary()) {
    try {
      start.prepareOutput();
    } catch (const std::exception&) {
      unusableOut = std::current_exception();
    }
  }
  const int code = ranks.fromPrimary(unusableOut ? kExitBadInput : 0);
  if (unusableOut) std::rethrow_exception(unusableOut);
  return code;
}

int runOnWorker(const Ranks& ranks, const StudyPlan& plan, const StudyOptions& options) {
  try {
    runStudyWorker(plan, options);
  } catch (const std::exception& e) {
    std::cerr << "granudamp rank " << ranks.rank() << ": " << e.what() << "\n";
    ranks.abortAll(kExitFailure);
  }
  return ranks.fromPrimary(0);
}

int runOnPrimary(const Ranks& ranks, const StudyPlan& plan, const StudyStart& start) {
  StudyOptions primary = start.options;
  primary.ranks = &ranks;
  int result = kExitFailure;
  try {
    result = start.runPrimary(plan, primary);
  } catch (...) {  // what runStudy throws once every rank is done is an error (exit 1)
    ranks.fromPrimary(kExitFailure);
    throw;
  }
  return ranks.fromPrimary(result);
}

}  // namespace

int runStudyOnEveryRank(const Ranks& ranks, const StudyStart& start) {
  std::exception_ptr problem;
  int code = 0;
  const std::optional<StudyPlan> plan = loadOnThisRank(start, problem, code);
  const StartAgreement agreement = ranks.agreeToStart(code, plan ? studyFingerprint(*plan) : "");
  if (agreement.code != 0) {
    // Rank 0 says what is wrong; another rank only when the problem is its own.
    if (problem && (ranks.primary() || !agreement.primaryFailed)) {
      if (!ranks.primary()) std::cerr << "granudamp rank " << ranks.rank() << ":\n";
      std::rethrow_exception(problem);
    }
    return agreement.code;
  }
  if (const int outCode = agreeOnOutput(ranks, start); outCode != 0) return outCode;
  return ranks.primary() ? runOnPrimary(ranks, *plan, start) : runOnWorker(ranks, *plan, start.options);
}

}  // namespace granudamp

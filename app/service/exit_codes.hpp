#pragma once
// The exit codes of shared/interface.md, named once: every verb returns one, and every rank of
// an MPI job ends with rank 0's.
namespace granudamp {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;   // anything but bad input; a run's warnings under --strict
inline constexpr int kExitBadInput = 2;  // bad input: nothing written under --out
// (3: GRANUDAMP_TEST_STOP_AFTER_RUNS's abrupt end, a test hook in study/study_runner.cpp, a
// layer below this one.)

// Stopped by SIGTERM or SIGINT (StopSignals) after checkpointing what was in flight: the
// shell's 128 + the signal.
inline int exitCodeForSignal(int signal) { return 128 + signal; }

}  // namespace granudamp

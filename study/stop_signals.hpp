#pragma once
// SIGTERM (Slurm's time limit, scancel, kill) and SIGINT (Ctrl-C), heard while a StopSignals
// lives: long work polls requested() and winds down, checkpointing what is in flight; the
// process then exits 128 + the signal (app/service/exit_codes.hpp).
#include <atomic>

namespace granudamp {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // puts the previous ones back
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  static const std::atomic<bool>& requested();
  static int signal();  // the one caught; 0: none
  // Another rank of an MPI job heard `signal`: this process stops as if it had caught it.
  static void request(int signal);

 private:
  void (*previousTerm_)(int);
  void (*previousInt_)(int);
};

}  // namespace granudamp

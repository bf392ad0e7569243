#pragma once
// Runs a point of a study until its response is periodic. The r.m.s. of x is taken over
// blocks of whole excitation periods; the response counts as steady when the last blocks
// agree with each other and with the blocks before them.
#include <complex>
#include <span>
#include <utility>
#include <vector>

#include "continuation_state.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace granudamp {

struct SteadyStateSettings {
  int blockPeriods = 5;    // excitation periods per block
  int blocks = 3;          // blocks that must agree (and are measured); 2x are compared
  double tolerance = 0.02; // relative, of the block r.m.s.
  double maxTime = 8.0;    // s of excitation; stop there unconverged (at least 2 x blocks run)
};

// The criterion on the block r.m.s. values seen so far (oldest first), in windows of
// `blocks` blocks. True when the last two windows' blocks scatter with a standard error of
// their mean within tolerance / 2 (periodic, not chaotic), the last window's mean is within
// tolerance of the one before (no drift), and, once three windows exist and move one way,
// the geometric tail of their trend (ratio capped at 0.9) is within tolerance too (no slow
// transient left). Tolerances are relative to the last window's mean.
bool isPeriodic(std::span<const double> blockRms, const SteadyStateSettings& settings);

struct SteadyRun {
  RunResult run;  // its window is the measured blocks; its rms over them
  bool converged = false;
  double excitedTime = 0.0;       // s of excitation simulated
  std::vector<double> blockRms;   // m, every block in order
  ContinuationState end;
};

// X / a of the bare primary system (eq. (1) without particles) driven at f: x = Im(X e^{iwt})
// for u = a sin(wt).
std::complex<double> bareResponse(const PrimarySystem& primary, double frequency);
// A base-mode scene without particles is linear: it starts on its closed-form steady state.
bool startsOnClosedForm(const Scene& scene);
// The displacement and velocity at t = 0 of that steady state.
std::pair<double, double> bareSteadyStateStart(const Scene& scene);

// A scene that startsOnClosedForm starts there, instead of waiting some 5 decay times 2M/c
// (25 s for Table 1) for its free vibration to die out; it takes no `start`. Otherwise,
// without `start`: place, settle for time.settle, then excite; with `start` (a chain
// neighbour's end state, same particles): no settling, excite from that state; tangential
// springs start unloaded, which costs one contact time of friction history.
// Throws SimulationError when the run becomes unstable.
SteadyRun runSteadyState(const Scene& scene, const SteadyStateSettings& settings,
                         const ContinuationState* start = nullptr);

}  // namespace granudamp

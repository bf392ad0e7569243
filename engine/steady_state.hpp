#pragma once
// Runs a point of a study until the r.m.s. of x is known to a stated precision. x is
// measured in blocks of whole excitation periods; the warm-up is deleted from the block
// series (MSER) and the rest gives the estimate and its confidence interval (batch means,
// output_analysis.hpp). The run stops as soon as that interval is narrow enough.
#include <complex>
#include <span>
#include <vector>

#include "continuation_state.hpp"
#include "output_analysis.hpp"
#include "primary_state.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace granudamp {

struct SteadyStateSettings {
  int blockPeriods = 1;      // excitation periods per block, the unit of the series
  int blocks = 20;           // blocks kept after the warm-up before a run may stop
  double precision = 0.03;   // the interval's half-width over the r.m.s. to stop at
  double confidence = kConfidence;  // of the interval
  int starts = 2;            // independent starts a study pools (one run is one start)
  double maxTime = 8.0;      // s of excitation; stop there with the interval reached
  // s of excitation a start runs at least near resonance (a base drive that does not start
  // on the rigid system's steady state): there a bed can hold a plateau for seconds before
  // it leaves it, which neither rule below can tell from a steady state (docs/studies.md).
  double resonanceTime = 0.0;
  bool rigidStart = true;    // start where startsOnRigidSteadyState (false: from rest)
  // A characterization point (a prescribed harmonic cavity): the run resolves the bed's force
  // on the fundamental (bed_force.hpp) and stops when that is precise (bedForcePrecise), not
  // on the r.m.s. of X, which the drive prescribes.
  bool resolveBedForce = false;
};

// True when the estimate of the blocks so far may stop the run: the warm-up is over (MSER's
// cut lies in the first half), the batches are independent, the kept blocks show no drift
// (their halves agree within their interval, or within the precision), at least
// settings.blocks blocks are kept, and the interval's relative half-width is within
// settings.precision.
bool precisionReached(const RmsEstimate& estimate, const SteadyStateSettings& settings);
// True when the band of the kept blocks (bandEstimate) may stop the run instead: at least
// settings.blocks blocks kept, no drift (as above), and every kept block's r.m.s. within the
// precision: the band's relative half-width at most settings.precision. Asked only when
// precisionReached is not, and only of a run not near resonance (started on the rigid
// system's or the bare primary's steady state, or a prescribed cavity), where a response is
// the forced motion and a dying beat; the run then reports the band as its interval.
bool bandReached(const RmsEstimate& band, const SteadyStateSettings& settings);

// The estimate of the blocks so far (every block's mean square, in order) and whether the
// run may stop on it: precisionReached on batch means, or else bandReached, whose band is
// then the estimate's interval.
struct BlocksJudged {
  RmsEstimate estimate;
  bool stop = false;
};
// `bandAllowed`: the run is not near resonance (it started on a closed-form steady state, or
// the cavity's motion is prescribed), so the band may stop it.
BlocksJudged judgeBlocks(std::span<const double> blockMeanSquares,
                         const SteadyStateSettings& settings, bool bandAllowed);

// The rule is asked at settings.blocks blocks and then each time the series has grown by
// 10%, not after every block: every look is a chance to stop on an interval that happens to
// be narrow. On AR(1) series (phi = 0.5, 2% asked) looking after every block covers the mean
// 91.6% of the time, looking at 10% growth 93.3%, for 18% more blocks (docs/studies.md).
inline constexpr double kLookGrowth = 1.1;
// The block count of the next look after one at `blocks`.
int nextLookAt(int blocks);

struct SteadyRun {
  RunResult run;  // its window: the blocks after the warm-up; rms and interval over them
  bool converged = false;         // precisionReached before max_time
  double excitedTime = 0.0;       // s of excitation simulated
  double warmupTime = 0.0;        // s of excitation deleted as transient
  std::vector<double> blockRms;   // m, every block in order
  bool rigidStart = false;        // started on the rigid system's steady state
  ContinuationState end;
};

// X / a of the bare primary system (eq. (1) without particles) driven at f: x = Im(X e^{iwt})
// for u = a sin(wt).
std::complex<double> bareResponse(const PrimarySystem& primary, double frequency);
// x / F0 of the bare primary under a force F0 sin(wt) on M (the receptance).
std::complex<double> receptance(const PrimarySystem& primary, double frequency);
// A harmonic base or force drive without particles is linear: it starts on its closed-form
// steady state.
bool startsOnClosedForm(const Scene& scene);
// The structure at t = 0 of a linear steady state: the cavity's displacement and velocity,
// with several modes also each mode's q and q' (structure_response.hpp).
struct SteadyStateStart {
  double position = 0.0, velocity = 0.0;  // m, m/s
  ModalStart modes;
};
// That of the bare structure.
SteadyStateStart bareSteadyStateStart(const Scene& scene);

// Base mode with particles, far enough from resonance that the bed moves with the cavity
// (|X / a| of the rigid system, primary plus bed mass, at most kRigidStartAmplification; a
// force drive's over the static response):
// the excitation starts the primary on that system's closed-form steady state and the bed
// with the cavity's velocity, instead of at rest. Below resonance that removes the free
// vibration which decays over 2M/c = 5 s.
inline constexpr double kRigidStartAmplification = 5.0;
bool startsOnRigidSteadyState(const Scene& scene);
// The structure at t = 0 of the rigid system's steady state (several modes: the bed a mass
// on the cavity, Z = m_bed w^2).
SteadyStateStart rigidSteadyStateStart(const Scene& scene);

// A scene that startsOnClosedForm starts there, instead of waiting some 5 decay times 2M/c
// (25 s for Table 1) for its free vibration to die out; it takes no `start`. Otherwise,
// without `start`: place, settle for time.settle, then excite; with `start` (a chain
// neighbour's end state, same particles): no settling, excite from that state; tangential
// springs start unloaded, which costs one contact time of friction history. Either way a
// scene that startsOnRigidSteadyState has its primary put there, the particles keeping their
// motion relative to the cavity.
// A free decay is run as a fixed run (runSimulation) of its duration, from the settled bed:
// no continuation, "converged" by definition; its analysis is the run's decay.
// Throws SimulationError when the run becomes unstable.
// With checkpoints (run_driver.hpp): written as it goes, resumed from, stopped.
SteadyRun runSteadyState(const Scene& scene, const SteadyStateSettings& settings,
                         const ContinuationState* start = nullptr,
                         const RunCheckpoints* checkpoints = nullptr);

}  // namespace granudamp

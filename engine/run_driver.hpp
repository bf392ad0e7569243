#pragma once
// The one run driver of a fixed run (simulation.cpp) and a steady-state run
// (steady_state.cpp): it places or continues the particles, settles them or starts the
// excitation at once, lets its caller step and measure the excitation, and summarizes.
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "bed_force.hpp"
#include "continuation_state.hpp"
#include "decay_analysis.hpp"
#include "simulation.hpp"
#include "state_bytes.hpp"
#include "world.hpp"

namespace granudamp {

// x measured over the excited steps (firstStep, lastStep].
struct DisplacementBlock {
  long firstStep = 0, lastStep = 0;
  double sumSquares = 0.0;      // m^2, of x
  double maxAbs = 0.0;          // m, of |x|
  double wallWorkBefore = 0.0;  // J, the ledger's wall work after step firstStep
  BedForceSums bedForce;        // a characterization's (ExcitedRun::resolveBedForce)
};

class RunCheckpointer;

// A random drive's input s(t) (u, F or X) and response (x, or for a prescribed cavity the
// bed's force on it) sampled every `interval` excited steps after step `after`: the spectra.
struct SpectrumSamples {
  long after = 0, interval = 1;
  std::vector<double> input, response;
};

// Steps the excited phase, capturing the recorder's frames on the way. It keeps the blocks it
// measured: a run resumed from a checkpoint replays its caller's requests up to there from
// them (advanceTo and measureTo of steps already done return at once, with the same blocks),
// so that the caller's measurement is rebuilt with the same bits.
class ExcitedRun {
 public:
  ExcitedRun(World& world, const FrameRecorder* recorder, const SeriesRecorder* series)
      : world_(world), recorder_(recorder), series_(series) {}

  long stepsDone() const { return step_; }
  const World& world() const { return world_; }
  // Steps on to excited step `last`, measuring nothing.
  void advanceTo(long last);
  // Steps on to excited step `last`, measuring x after each step.
  DisplacementBlock measureTo(long last);

  void checkpointWith(RunCheckpointer* checkpointer) { checkpointer_ = checkpointer; }
  // A free decay: the tracker sees every step's x and the bed's speed relative to the cavity.
  void trackDecay(DecayTracker* tracker) { decay_ = tracker; }
  void sampleSpectra(SpectrumSamples* samples) { spectra_ = samples; }
  // A prescribed harmonic cavity of this frequency (Hz): every block also sums the bed's
  // force against the drive's sin and cos (a characterization's fundamental).
  void resolveBedForce(double frequency) { bedForceOmega_ = 2.0 * M_PI * frequency; }
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  void stepOnce();

  World& world_;
  const FrameRecorder* recorder_;
  const SeriesRecorder* series_;
  RunCheckpointer* checkpointer_ = nullptr;
  DecayTracker* decay_ = nullptr;
  SpectrumSamples* spectra_ = nullptr;
  double bedForceOmega_ = 0.0;  // rad/s; 0: blocks do not resolve the bed's force
  std::size_t nextFrame_ = 0;
  long step_ = 0;
  std::vector<DisplacementBlock> measured_;  // every finished block, in order
  std::size_t replayed_ = 0;                 // of them, handed to the caller since the start
  std::optional<DisplacementBlock> current_; // the block being measured
};

// A run's checkpoints: its whole state (the world, the measurement so far, the initial
// energy) every `intervalSteps` steps, handed to `write`. A run given `resume`, such a state
// of the same scene and start, continues from it and ends with the bits of the run that wrote
// it. Once `stop` is set, the run writes one after its current step and throws RunStopped.
struct RunCheckpoints {
  long intervalSteps = 0;  // 0: none but the one a stop writes
  std::function<void(const std::vector<unsigned char>& state)> write;
  std::span<const unsigned char> resume;  // empty: start afresh
  const std::atomic<bool>* stop = nullptr;
};

// The run was stopped on request, its state written as a checkpoint.
class RunStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How a run starts. Settling: the placed particles settle for time.settle with the cavity
// held. Otherwise the excitation starts at once, the primary (base mode) at the given
// displacement and velocity, a structure of several modes each mode at its own.
struct RunStart {
  const ContinuationState* state = nullptr;  // the particles' start; none: the placement
  bool settle = true;
  double cavityPosition = 0.0, cavityVelocity = 0.0;  // m, m/s
  ModalStart modes;  // several modes: each mode's q and q' (the cavity's X, V follow from them)
  double bedVelocityShift = 0.0;  // m/s in x, added to every particle as the excitation starts
  const FrameRecorder* recorder = nullptr;            // frames also track orientations
  const SeriesRecorder* series = nullptr;
  const RunCheckpoints* checkpoints = nullptr;
  // The excited run's own measurements (a free decay's, a random drive's spectra): set before
  // a checkpoint is resumed, which holds them.
  DecayTracker* decay = nullptr;
  SpectrumSamples* spectra = nullptr;
};

// `excite` steps the excitation and fills the result's measurement (window, displacement,
// power, excitedSteps) from what ExcitedRun returns, never from the world's state between
// its calls (a resumed run replays them); the driver fills the rest. Throws SimulationError
// when the run becomes unstable, RunStopped when it is stopped, std::invalid_argument when
// the state to resume from is not one of this scene's.
using Excite = std::function<void(ExcitedRun& run, RunResult& r)>;
RunResult driveRun(const Scene& scene, const RunStart& start, const Excite& excite);

}  // namespace granudamp

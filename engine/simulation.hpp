#pragma once
// One run of the paper's procedure: settle under gravity, excite, measure.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "bed_force.hpp"
#include "decay_analysis.hpp"
#include "energy.hpp"
#include "output_analysis.hpp"
#include "spectral.hpp"
#include "scene.hpp"
#include "world.hpp"

namespace granudamp {

// The measurement window: the last whole excitation periods that fit in time.window,
// ending at the end of the excited time.
struct MeasurementWindow {
  double start = 0.0;  // s from the start of the excitation
  double end = 0.0;    // s
  int periods = 0;
  long firstStep = 0;  // excited steps (firstStep, lastStep] are sampled
  long lastStep = 0;
};
MeasurementWindow measurementWindow(const Scene& scene);

struct EnergyBalance {
  double workIn = 0.0;      // J, support work (base), force work (force) or wall work (prescribed)
  double storedChange = 0.0;
  double dissipated = 0.0;
  double residual = 0.0;    // workIn - (storedChange + dissipated)
  double relativeError = 0.0;  // |residual| / workIn (no work in: / max(dissipated, initial KE + elastic))
};
EnergyBalance energyBalance(ExcitationMode mode, const EnergyLedger& ledger,
                            const EnergyState& initial, const EnergyState& final);

struct RunResult {
  double rmsDisplacement = 0.0;  // m, primary x (base) or cavity X (prescribed) over the window
  RmsEstimate rmsInterval;       // its confidence interval, over the window's periods
  double maxDisplacement = 0.0;  // m, max |x| over the window
  MeasurementWindow window;
  double powerInput = 0.0;       // W, mean power of the walls into the particles over the window
  std::optional<DecayAnalysis> decay;  // a free decay's, over the whole excited time
  // A random drive's, over the window: the input s(t) (u, F or X) to the response (x, or a
  // prescribed cavity's bed force), sampled every spectraInterval s.
  std::optional<TransferEstimate> spectra;
  double spectraInterval = 0.0;   // s
  double inputRms = 0.0;          // the input's r.m.s. over the window (its unit)
  // A characterization's (SteadyStateSettings::resolveBedForce), over the window.
  std::optional<BedForceEstimate> bedForce;
  EnergyBalance balance;
  EnergyLedger ledger;
  EnergyState initialEnergy, finalEnergy;
  int particleCount = 0;
  int threads = 1;                  // of the world's step (Scene::threads)
  const char* contactKernel = "";  // laneIsa(): the contact law's instruction set
  long settleSteps = 0, excitedSteps = 0;
  double timeStep = 0.0;
  double wallSeconds = 0.0, excitedWallSeconds = 0.0;
  double particleStepsPerSecond = 0.0;  // excited phase
  double maxOverlapRatio = 0.0;
  int particlesOutside = 0;
  long neighborRebuilds = 0;
  std::uint64_t stateHash = 0;  // FNV-1a of the final particle and cavity state
  StageTimes stageTimes;
  ActiveTerms active;
};

// Captures frames during the excited phase (trajectories): after each listed excited step
// (increasing), `capture` sees the world. The engine knows no file format.
struct FrameRecorder {
  std::vector<long> steps;
  std::function<void(const World&)> capture;
};

// Samples the excited phase every `interval` steps (a time series): at its start (step 0),
// after every multiple of `interval`, and after its last step.
struct SeriesRecorder {
  long interval = 1;
  std::function<void(const World&)> sample;
};

// Excited steps of frames every `interval` seconds over the last `span` seconds (the end of
// the span included, its start not).
std::vector<long> frameSteps(const Scene& scene, double interval, double span);

// FNV-1a over bytes, continuing from `hash` (start with kFnvOffset).
inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnvOffset);

// FNV-1a over the bytes of the particle and cavity state: equal hashes, equal states.
std::uint64_t stateHash(const World& world);

struct RunCheckpoints;  // run_driver.hpp

// Throws SimulationError (with a diagnosis) when the run becomes unstable; with checkpoints,
// RunStopped when it is stopped and std::invalid_argument for a state not of this scene.
RunResult runSimulation(const Scene& scene, const FrameRecorder* recorder = nullptr,
                        const SeriesRecorder* series = nullptr,
                        const RunCheckpoints* checkpoints = nullptr);

}  // namespace granudamp

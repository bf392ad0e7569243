#pragma once
// The one run driver of a fixed run (simulation.cpp) and a steady-state run
// (steady_state.cpp): it places or continues the particles, settles them or starts the
// excitation at once, lets its caller step and measure the excitation, and summarizes.
#include <cstddef>
#include <functional>

#include "continuation_state.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace granudamp {

// x measured over the excited steps (firstStep, lastStep].
struct DisplacementBlock {
  long firstStep = 0, lastStep = 0;
  double sumSquares = 0.0;      // m^2, of x
  double maxAbs = 0.0;          // m, of |x|
  double wallWorkBefore = 0.0;  // J, the ledger's wall work after step firstStep
};

// Steps the excited phase, capturing the recorder's frames on the way.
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

 private:
  void stepOnce();

  World& world_;
  const FrameRecorder* recorder_;
  const SeriesRecorder* series_;
  std::size_t nextFrame_ = 0;
  long step_ = 0;
};

// How a run starts. Settling: the placed particles settle for time.settle with the cavity
// held. Otherwise the excitation starts at once, the primary (base mode) at the given
// displacement and velocity.
struct RunStart {
  const ContinuationState* state = nullptr;  // the particles' start; none: the placement
  bool settle = true;
  double cavityPosition = 0.0, cavityVelocity = 0.0;  // m, m/s
  double bedVelocityShift = 0.0;  // m/s in x, added to every particle as the excitation starts
  const FrameRecorder* recorder = nullptr;            // frames also track orientations
  const SeriesRecorder* series = nullptr;
};

// `excite` steps the excitation and fills the result's measurement (window, displacement,
// power, excitedSteps); the driver fills the rest. Throws SimulationError when the run
// becomes unstable.
using Excite = std::function<void(ExcitedRun& run, RunResult& r)>;
RunResult driveRun(const Scene& scene, const RunStart& start, const Excite& excite);

}  // namespace granudamp

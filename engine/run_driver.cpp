#include "run_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "placement.hpp"

namespace granudamp {

namespace {

// Fills the parts of a result that follow from the world at the end of a run (energy
// balance against r.initialEnergy, overlap, escapes, hash, stage times, active terms) and
// the timings (particle-steps per second from r.particleCount and r.excitedSteps).
void summarizeRun(const Scene& scene, const World& world, double wallSeconds,
                  double excitedWallSeconds, RunResult& r) {
  r.wallSeconds = wallSeconds;
  r.excitedWallSeconds = excitedWallSeconds;
  r.particleStepsPerSecond =
      excitedWallSeconds > 0.0
          ? static_cast<double>(r.particleCount) * static_cast<double>(r.excitedSteps) /
                excitedWallSeconds
          : 0.0;
  r.finalEnergy = world.energyState();
  r.ledger = world.ledger();
  r.balance = energyBalance(scene.excitation.mode, r.ledger, r.initialEnergy, r.finalEnergy);
  r.maxOverlapRatio = world.maxOverlapRatio();
  r.particlesOutside = world.particlesOutside();
  r.neighborRebuilds = world.neighborRebuilds();
  r.stateHash = stateHash(world);
  r.stageTimes = world.stageTimes();
  r.active = world.activeTerms();
}

// initial += after - before, term by term.
void addChange(EnergyState& initial, const EnergyState& before, const EnergyState& after) {
  for (double EnergyState::*term :
       {&EnergyState::translational, &EnergyState::rotational, &EnergyState::gravity,
        &EnergyState::normalElastic, &EnergyState::tangentialElastic,
        &EnergyState::primaryKinetic, &EnergyState::primarySpring}) {
    initial.*term += after.*term - before.*term;
  }
}

CavityDrive excitedDrive(const Scene& scene) {
  return scene.excitation.mode == ExcitationMode::Base ? CavityDrive::Coupled
                                                        : CavityDrive::Harmonic;
}

}  // namespace

void ExcitedRun::stepOnce() {
  world_.step();
  ++step_;
  if (recorder_ && nextFrame_ < recorder_->steps.size() && recorder_->steps[nextFrame_] == step_) {
    recorder_->capture(world_);
    ++nextFrame_;
  }
  if (series_ && step_ % series_->interval == 0) series_->sample(world_);
}

void ExcitedRun::advanceTo(long last) {
  while (step_ < last) stepOnce();
}

DisplacementBlock ExcitedRun::measureTo(long last) {
  DisplacementBlock block{step_, last, 0.0, 0.0, world_.ledger().wallWork};
  while (step_ < last) {
    stepOnce();
    const double x = world_.cavityPosition();
    block.sumSquares += x * x;
    block.maxAbs = std::max(block.maxAbs, std::abs(x));
  }
  return block;
}

RunResult driveRun(const Scene& scene, const RunStart& start, const Excite& excite) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point begin = Clock::now();
  ParticleStore particles = placeParticles(scene);
  if (start.state) applyContinuation(*start.state, particles);
  World world(scene, std::move(particles));
  world.trackOrientation(start.recorder != nullptr);
  RunResult r;
  r.particleCount = world.particles().size();
  r.threads = std::max(1, scene.threads);
  r.contactKernel = laneIsa();
  r.timeStep = scene.time.step;
  if (start.settle) {
    r.initialEnergy = world.energyState();
    world.setDrive(CavityDrive::Held);
    r.settleSteps = std::lround(scene.time.settle / scene.time.step);
    for (long s = 0; s < r.settleSteps; ++s) world.step();
    // A settled bed may start moving, on a moving primary: the energy that puts in counts
    // as initial energy, as it would have been had the run started that way.
    const EnergyState before = world.energyState();
    world.setDrive(excitedDrive(scene), start.cavityPosition, start.cavityVelocity);
    world.shiftParticleVelocities(start.bedVelocityShift);
    addChange(r.initialEnergy, before, world.energyState());
  } else {
    world.setDrive(excitedDrive(scene), start.cavityPosition, start.cavityVelocity);
    world.shiftParticleVelocities(start.bedVelocityShift);
    r.initialEnergy = world.energyState();
  }
  const Clock::time_point excitedStart = Clock::now();
  ExcitedRun run(world, start.recorder, start.series);
  if (start.series) start.series->sample(world);
  excite(run, r);
  if (start.series && run.stepsDone() % start.series->interval != 0) start.series->sample(world);
  const Clock::time_point end = Clock::now();
  summarizeRun(scene, world, std::chrono::duration<double>(end - begin).count(),
               std::chrono::duration<double>(end - excitedStart).count(), r);
  return r;
}

}  // namespace granudamp

#include "run_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "drive_frame.hpp"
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
  return scene.excitation.mode == ExcitationMode::Prescribed ? CavityDrive::Prescribed
                                                              : CavityDrive::Coupled;
}

// Where the run is: what a checkpoint holds besides the world and the excited run.
struct DriverProgress {
  bool excited = false;    // past settling and the start of the excitation
  long settled = 0;        // settling steps done
  EnergyState initial;     // the run's initial energy (RunResult::initialEnergy)
  double wallSeconds = 0.0, excitedWallSeconds = 0.0;  // of the processes before this one
};

constexpr std::uint32_t kRunStateMagic = 0x53524447;  // "GDRS"
constexpr std::uint32_t kRunStateVersion = 5;  // 4: blocks hold the bed force's sums; 5: modes

double dissipatedSoFar(const EnergyLedger& ledger) {
  return ledger.normalDamping + ledger.friction;
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

// Writes the run's state when a checkpoint is due, and stops the run when asked.
class RunCheckpointer {
 public:
  // begin: when this process started the run; the clocks of the run's time are kept here.
  RunCheckpointer(const RunCheckpoints* checkpoints, const World& world, const ExcitedRun& run,
                  DriverProgress& progress, Clock::time_point begin)
      : checkpoints_(checkpoints), world_(world), run_(run), progress_(progress), begin_(begin) {}

  void startExcitedClock() { excitedBegin_ = Clock::now(); }
  // The progress with this process's wall time added to the earlier processes'.
  DriverProgress elapsed() const {
    DriverProgress now = progress_;
    now.wallSeconds += secondsSince(begin_);
    if (now.excited) now.excitedWallSeconds += secondsSince(excitedBegin_);
    return now;
  }
  void afterStep() {
    if (!checkpoints_) return;
    const bool stop = checkpoints_->stop && checkpoints_->stop->load(std::memory_order_relaxed);
    const long interval = checkpoints_->intervalSteps;
    if (!stop && (interval <= 0 || world_.stepIndex() % interval != 0)) return;
    checkpoints_->write(state());
    if (stop) throw RunStopped("stopped at step " + std::to_string(world_.stepIndex()));
  }

 private:
  std::vector<unsigned char> state() const {
    ByteWriter out;
    out.value(kRunStateMagic);
    out.value(kRunStateVersion);
    const DriverProgress now = elapsed();
    out.value(now);
    world_.saveState(out);
    if (now.excited) run_.save(out);
    return out.take();
  }

  const RunCheckpoints* checkpoints_;
  const World& world_;
  const ExcitedRun& run_;
  DriverProgress& progress_;
  Clock::time_point begin_, excitedBegin_ = Clock::now();
};

namespace {

// Puts a checkpoint's state into a freshly made world and run.
DriverProgress resumeRun(std::span<const unsigned char> state, World& world, ExcitedRun& run) {
  ByteReader in(state, "the checkpoint's run state");
  if (in.value<std::uint32_t>() != kRunStateMagic ||
      in.value<std::uint32_t>() != kRunStateVersion) {
    in.fail("is not a run state of this version");
  }
  const auto progress = in.value<DriverProgress>();
  world.loadState(in);
  if (progress.excited) run.load(in);
  in.expectEnd();
  return progress;
}

}  // namespace

void ExcitedRun::stepOnce() {
  world_.step();
  ++step_;
  if (current_) {
    const double x = world_.cavityPosition();
    current_->sumSquares += x * x;
    current_->maxAbs = std::max(current_->maxAbs, std::abs(x));
    if (bedForceOmega_ > 0.0) {
      const double force = -world_.primary().wallForceX;  // the bed's on the cavity
      const double phase = bedForceOmega_ * world_.driveTime();
      BedForceSums& f = current_->bedForce;
      f.sinSum += force * std::sin(phase);
      f.cosSum += force * std::cos(phase);
      f.sum += force;
      f.squares += force * force;
    }
  }
  if (decay_) {
    const bool bed = world_.particles().size() > 0;
    decay_->add(world_.driveTime(), world_.cavityPosition(),
                bed ? std::abs(world_.bedVelocity() - world_.cavityVelocity()) : 0.0);
  }
  if (spectra_ && step_ > spectra_->after && (step_ - spectra_->after) % spectra_->interval == 0) {
    const PrimaryState& p = world_.primary();
    const bool prescribed = p.drive == CavityDrive::Prescribed;
    spectra_->input.push_back(prescribed ? p.position
                              : p.target == SignalTarget::Mass ? p.drivingForce
                                                               : p.support);
    spectra_->response.push_back(prescribed ? -p.wallForceX : p.position);
  }
  if (recorder_ && nextFrame_ < recorder_->steps.size() && recorder_->steps[nextFrame_] == step_) {
    recorder_->capture(world_);
    ++nextFrame_;
  }
  if (series_ && step_ % series_->interval == 0) series_->sample(world_);
  if (checkpointer_) checkpointer_->afterStep();
}

void ExcitedRun::advanceTo(long last) {
  while (step_ < last) stepOnce();
}

DisplacementBlock ExcitedRun::measureTo(long last) {
  if (replayed_ < measured_.size()) {
    if (measured_[replayed_].lastStep != last) {
      throw std::invalid_argument("the checkpoint's blocks are not this run's");
    }
    return measured_[replayed_++];
  }
  if (!current_) {
    current_ = DisplacementBlock{step_, last, 0.0, 0.0, world_.ledger().wallWork, {}};
    current_->bedForce.dissipatedBefore = dissipatedSoFar(world_.ledger());
  }
  if (current_->lastStep != last) {
    throw std::invalid_argument("the checkpoint's block in progress is not this run's");
  }
  while (step_ < last) stepOnce();
  current_->bedForce.wallWorkAfter = world_.ledger().wallWork;
  current_->bedForce.dissipatedAfter = dissipatedSoFar(world_.ledger());
  measured_.push_back(*current_);
  current_.reset();
  return measured_[replayed_++];
}

void ExcitedRun::save(ByteWriter& out) const {
  out.value(step_);
  out.value(static_cast<std::uint64_t>(nextFrame_));
  out.values(measured_);
  out.value(current_.has_value());
  out.value(current_.value_or(DisplacementBlock{}));
  if (decay_) decay_->save(out);
  if (spectra_) {
    out.values(spectra_->input);
    out.values(spectra_->response);
  }
}

void ExcitedRun::load(ByteReader& in) {
  step_ = in.value<long>();
  nextFrame_ = static_cast<std::size_t>(in.value<std::uint64_t>());
  in.values(measured_);
  replayed_ = 0;
  const bool measuring = in.value<bool>();
  const auto block = in.value<DisplacementBlock>();
  current_.reset();
  if (measuring) current_ = block;
  if (decay_) decay_->load(in);
  if (spectra_) {
    in.values(spectra_->input);
    in.values(spectra_->response);
  }
}

RunResult driveRun(const Scene& userScene, const RunStart& start, const Excite& excite) {
  const Clock::time_point begin = Clock::now();
  const Scene scene = engineScene(userScene);
  ParticleStore particles = placeParticles(scene);
  if (start.state) applyContinuation(*start.state, particles);
  World world(scene, std::move(particles));
  world.trackOrientation(start.recorder != nullptr);
  RunResult r;
  r.particleCount = world.particles().size();
  r.threads = std::max(1, scene.threads);
  r.contactKernel = laneIsa();
  r.timeStep = scene.time.step;
  r.settleSteps = start.settle ? std::lround(scene.time.settle / scene.time.step) : 0;
  ExcitedRun run(world, start.recorder, start.series);
  run.trackDecay(start.decay);
  run.sampleSpectra(start.spectra);
  const RunCheckpoints* checkpoints = start.checkpoints;
  const bool resumed = checkpoints && !checkpoints->resume.empty();
  DriverProgress progress;
  if (resumed) progress = resumeRun(checkpoints->resume, world, run);
  RunCheckpointer checkpointer(checkpoints, world, run, progress, begin);
  run.checkpointWith(&checkpointer);
  if (!progress.excited) {
    if (start.settle) {
      if (!resumed) {
        progress.initial = world.energyState();
        world.setDrive(CavityDrive::Held);
      }
      for (; progress.settled < r.settleSteps; checkpointer.afterStep()) {
        world.step();
        ++progress.settled;
      }
      // A settled bed may start moving, on a moving primary: the energy that puts in counts
      // as initial energy, as it would have been had the run started that way.
      const EnergyState before = world.energyState();
      world.setDrive(excitedDrive(scene), start.cavityPosition, start.cavityVelocity, start.modes);
      world.shiftParticleVelocities(start.bedVelocityShift);
      addChange(progress.initial, before, world.energyState());
    } else {
      world.setDrive(excitedDrive(scene), start.cavityPosition, start.cavityVelocity, start.modes);
      world.shiftParticleVelocities(start.bedVelocityShift);
      progress.initial = world.energyState();
    }
    progress.excited = true;
    if (start.series) start.series->sample(world);
  }
  checkpointer.startExcitedClock();
  excite(run, r);
  if (start.series && run.stepsDone() % start.series->interval != 0) start.series->sample(world);
  r.initialEnergy = progress.initial;
  const DriverProgress done = checkpointer.elapsed();
  summarizeRun(scene, world, done.wallSeconds, done.excitedWallSeconds, r);
  // result.json names the user's walls: the engine's floor of a vertical drive is its -x.
  r.active.wallsTouched = DriveFrame(userScene.excitation.direction, userScene.cavity.length)
                              .wallMask(r.active.wallsTouched);
  return r;
}

}  // namespace granudamp

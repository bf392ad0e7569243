#include "steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include "drive_frame.hpp"
#include "run_driver.hpp"
#include "structure_response.hpp"

namespace granudamp {

int nextLookAt(int blocks) {
  return std::max(blocks + 1, static_cast<int>(std::ceil(kLookGrowth * blocks)));
}

namespace {

// A drift far below the precision asked for is no reason to go on: it bounds what is left
// of the transient (a mean square's relative drift d moves the r.m.s. by about d / 2).
bool settled(const RmsEstimate& estimate, const SteadyStateSettings& settings) {
  return estimate.stationary || std::abs(estimate.relativeDrift) <= settings.precision;
}

}  // namespace

bool precisionReached(const RmsEstimate& estimate, const SteadyStateSettings& settings) {
  return estimate.warmupEnded && estimate.independentBatches && settled(estimate, settings) &&
         estimate.blocksUsed >= settings.blocks &&
         estimate.rms.relativeHalfWidth() <= settings.precision;
}

bool bandReached(const RmsEstimate& band, const SteadyStateSettings& settings) {
  return band.band && settled(band, settings) && band.blocksUsed >= settings.blocks &&
         band.rms.relativeHalfWidth() <= settings.precision;
}

BlocksJudged judgeBlocks(std::span<const double> blockMeanSquares,
                         const SteadyStateSettings& settings, bool bandAllowed) {
  BlocksJudged out{estimateRms(blockMeanSquares, settings.confidence, true)};
  out.stop = precisionReached(out.estimate, settings);
  if (!bandAllowed) return out;
  if (const RmsEstimate band = bandEstimate(blockMeanSquares, out.estimate);
      !out.stop && bandReached(band, settings)) {
    out.estimate = band;
    out.stop = true;
  }
  return out;
}

std::complex<double> bareResponse(const PrimarySystem& p, double frequency) {
  const double w = 2.0 * M_PI * frequency;
  return std::complex<double>(p.stiffness, p.damping * w) /
         std::complex<double>(p.stiffness - p.mass * w * w, p.damping * w);
}

std::complex<double> receptance(const PrimarySystem& p, double frequency) {
  const double w = 2.0 * M_PI * frequency;
  return 1.0 / std::complex<double>(p.stiffness - p.mass * w * w, p.damping * w);
}

namespace {

// A harmonic drive on the primary (base or force): the ones with a linear steady state.
bool harmonicOnPrimary(const Excitation& e) {
  return e.signal == SignalKind::Harmonic &&
         (e.mode == ExcitationMode::Base || e.mode == ExcitationMode::Force);
}

// The complex amplitude of x (x = Im(X e^{iwt})) of a linear primary system under a harmonic
// drive on it, and its amplification over the static response (a, or F0 / k).
std::complex<double> harmonicResponse(const PrimarySystem& primary, const Excitation& e) {
  return e.mode == ExcitationMode::Force ? e.forceAmplitude * receptance(primary, e.frequency)
                                         : e.amplitude * bareResponse(primary, e.frequency);
}
double amplification(const PrimarySystem& primary, const Excitation& e) {
  return e.mode == ExcitationMode::Force
             ? std::abs(receptance(primary, e.frequency)) * primary.stiffness
             : std::abs(bareResponse(primary, e.frequency));
}

}  // namespace

bool startsOnClosedForm(const Scene& scene) {
  int particles = 0;
  for (const Species& s : scene.species) particles += s.count;
  return particles == 0 && harmonicOnPrimary(scene.excitation);
}

namespace {

// The primary with the bed's mass added: the system when the bed moves with the cavity.
PrimarySystem rigidSystem(const Scene& scene) {
  PrimarySystem rigid = scene.primary;
  rigid.mass += bedMass(scene);
  return rigid;
}

// Several modes with the bed moving with the cavity: its impedance m_bed w^2.
StructureHarmonic rigidStructureResponse(const Scene& scene) {
  const double w = 2.0 * M_PI * scene.excitation.frequency;
  return structureResponse(scene.primary, scene.excitation, bedMass(scene) * w * w);
}

// |X| of several modes over the static response (a, or F0 sum phi p / k).
double structureAmplification(const Scene& scene) {
  const Excitation& e = scene.excitation;
  double statics = e.amplitude;
  if (e.mode == ExcitationMode::Force) {
    double flexibility = 0.0;
    for (int i = 0; i < modeCount(scene.primary); ++i) {
      const StructureMode& m = mode(scene.primary, i);
      flexibility += m.shape * m.participation / m.stiffness;
    }
    statics = std::abs(e.forceAmplitude * flexibility);
  }
  return std::abs(rigidStructureResponse(scene).cavity) / statics;
}

}  // namespace

bool startsOnRigidSteadyState(const Scene& scene) {
  if (!harmonicOnPrimary(scene.excitation) || startsOnClosedForm(scene)) return false;
  const double rigid = scene.primary.moreModes.empty()
                           ? amplification(rigidSystem(scene), scene.excitation)
                           : structureAmplification(scene);
  return rigid <= kRigidStartAmplification;
}

namespace {

// x and v at t = 0 of a linear primary system's steady state under the scene's excitation.
SteadyStateStart linearSteadyStateStart(const PrimarySystem& primary,
                                        const Excitation& excitation) {
  const std::complex<double> amplitude = harmonicResponse(primary, excitation);
  return {amplitude.imag(), 2.0 * M_PI * excitation.frequency * amplitude.real(), {}};
}

// The same of several modes: x = Im(X e^{iwt}) is Im(X) at t = 0, x' = w Re(X); each mode's.
SteadyStateStart modalSteadyStateStart(const StructureHarmonic& h, double frequency) {
  const double w = 2.0 * M_PI * frequency;
  SteadyStateStart start{h.cavity.imag(), w * h.cavity.real(), {}};
  for (std::size_t i = 0; i < h.modes.size(); ++i) {
    start.modes.position[i] = h.modes[i].imag();
    start.modes.velocity[i] = w * h.modes[i].real();
  }
  return start;
}

}  // namespace

SteadyStateStart rigidSteadyStateStart(const Scene& scene) {
  if (!scene.primary.moreModes.empty()) {
    return modalSteadyStateStart(rigidStructureResponse(scene), scene.excitation.frequency);
  }
  return linearSteadyStateStart(rigidSystem(scene), scene.excitation);
}

SteadyStateStart bareSteadyStateStart(const Scene& scene) {
  if (!scene.primary.moreModes.empty()) {
    return modalSteadyStateStart(structureResponse(scene.primary, scene.excitation, 0.0),
                                 scene.excitation.frequency);
  }
  return linearSteadyStateStart(scene.primary, scene.excitation);
}

namespace {

// The result's measurement: the blocks after the warm-up, converged or not.
void measureKeptBlocks(std::span<const DisplacementBlock> blocks, int deleted,
                       const RmsEstimate& estimate, const SteadyStateSettings& settings,
                       double dt, double wallWork, RunResult& r) {
  const auto measured = blocks.subspan(static_cast<std::size_t>(deleted));
  for (const DisplacementBlock& b : measured) {
    r.maxDisplacement = std::max(r.maxDisplacement, b.maxAbs);
  }
  r.window.firstStep = measured.front().firstStep;
  r.window.lastStep = measured.back().lastStep;
  r.window.start = static_cast<double>(r.window.firstStep) * dt;
  r.window.end = static_cast<double>(r.window.lastStep) * dt;
  r.window.periods = static_cast<int>(measured.size()) * settings.blockPeriods;
  r.rmsDisplacement = estimate.rms.value;
  r.rmsInterval = estimate;
  r.powerInput = (wallWork - measured.front().wallWorkBefore) / (r.window.end - r.window.start);
}

// Where a steady-state run starts: on the closed form, from a chain neighbour's end, or
// settled from the placement.
RunStart steadyStart(const Scene& scene, const ContinuationState* state, bool rigidStart) {
  RunStart start;
  start.state = state;
  start.settle = !state && !startsOnClosedForm(scene);
  const auto startOn = [&start](const SteadyStateStart& steady) {
    start.cavityPosition = steady.position;
    start.cavityVelocity = steady.velocity;
    start.modes = steady.modes;
  };
  if (startsOnClosedForm(scene)) {
    startOn(bareSteadyStateStart(scene));
  } else if (rigidStart && startsOnRigidSteadyState(scene)) {
    startOn(rigidSteadyStateStart(scene));
    // The particles keep their velocity relative to the cavity: at rest after settling.
    start.bedVelocityShift = start.cavityVelocity - (state ? state->cavityVelocity : 0.0);
  } else if (state && scene.excitation.mode != ExcitationMode::Prescribed) {
    start.cavityPosition = state->cavityPosition;
    start.cavityVelocity = state->cavityVelocity;
    std::copy(state->modePosition.begin(), state->modePosition.end(),
              start.modes.position.begin());
    std::copy(state->modeVelocity.begin(), state->modeVelocity.end(),
              start.modes.velocity.begin());
  }
  // A prescribed cavity starts at X = 0 on its own motion; a chain ends on whole periods,
  // where the particles last saw it there.
  return start;
}

}  // namespace

SteadyRun runSteadyState(const Scene& scene, const SteadyStateSettings& settings,
                         const ContinuationState* start, const RunCheckpoints* checkpoints) {
  SteadyRun out;
  if (scene.excitation.mode == ExcitationMode::Free) {
    // A decay has no steady state: the point is the whole decay of time.duration.
    out.run = runSimulation(scene, nullptr, nullptr, checkpoints);
    out.converged = true;
    out.excitedTime = static_cast<double>(out.run.excitedSteps) * scene.time.step;
    out.warmupTime = out.run.window.start;
    return out;
  }
  RunStart from = steadyStart(scene, start, settings.rigidStart);
  from.checkpoints = checkpoints;
  out.rigidStart = settings.rigidStart && startsOnRigidSteadyState(scene);
  out.run = driveRun(scene, from, [&](ExcitedRun& run, RunResult& r) {
    const double dt = scene.time.step;
    const double blockTime = settings.blockPeriods / referenceFrequency(scene);
    const int maxBlocks = std::max(
        settings.blocks, static_cast<int>(std::floor(settings.maxTime / blockTime + 1e-9)));
    // A base drive that could not start on a closed-form steady state is near resonance: the
    // rule is first asked once the start has run its resonance time, and the band not at all.
    const bool resonant = harmonicOnPrimary(scene.excitation) && !startsOnClosedForm(scene) &&
                          !out.rigidStart;
    const int firstLook = std::max(
        settings.blocks,
        resonant ? static_cast<int>(std::ceil(settings.resonanceTime / blockTime - 1e-9)) : 0);
    const Excitation& e = scene.excitation;
    if (settings.resolveBedForce) run.resolveBedForce(e.frequency);
    std::vector<DisplacementBlock> blocks;
    std::vector<double> meanSquares;
    std::vector<BedForceBlock> forceBlocks;
    RmsEstimate estimate;
    BedForceEstimate bedForce;
    int nextLook = std::min(firstLook, maxBlocks);
    for (int b = 1; b <= maxBlocks && !out.converged; ++b) {
      const DisplacementBlock& block =
          blocks.emplace_back(run.measureTo(std::lround(b * blockTime / dt)));
      const long steps = block.lastStep - block.firstStep;
      meanSquares.push_back(block.sumSquares / static_cast<double>(steps));
      out.blockRms.push_back(std::sqrt(meanSquares.back()));
      if (settings.resolveBedForce) {
        forceBlocks.push_back(resolveBlock(block.bedForce, block.wallWorkBefore, steps, dt,
                                           e.amplitude, e.frequency));
      }
      if (b < nextLook && b < maxBlocks) continue;
      nextLook = nextLookAt(b);
      const BlocksJudged judged = judgeBlocks(meanSquares, settings, !resonant);
      estimate = judged.estimate;
      out.converged = judged.stop;
      if (settings.resolveBedForce) {
        bedForce = estimateBedForce(forceBlocks, e.amplitude, e.frequency, settings.confidence);
        out.converged = bedForcePrecise(bedForce, forceBlocks, e.amplitude, e.frequency,
                                        settings.precision, settings.blocks);
      }
    }
    if (settings.resolveBedForce) r.bedForce = bedForce;
    measureKeptBlocks(blocks, settings.resolveBedForce ? bedForce.blocksDeleted
                                                       : estimate.blocksDeleted,
                      estimate, settings, dt, run.world().ledger().wallWork, r);
    r.excitedSteps = run.stepsDone();
    out.excitedTime = static_cast<double>(run.stepsDone()) * dt;
    out.warmupTime = r.window.start;
    out.end = captureContinuation(run.world());
  });
  return out;
}

}  // namespace granudamp

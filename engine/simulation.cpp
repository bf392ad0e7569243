#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "drive_frame.hpp"
#include "run_driver.hpp"

namespace granudamp {

MeasurementWindow measurementWindow(const Scene& scene) {
  MeasurementWindow w;
  const double period = 1.0 / referenceFrequency(scene);
  const double dt = scene.time.step;
  w.periods = static_cast<int>(std::floor(scene.time.window / period + 1e-9));
  w.lastStep = std::lround(scene.time.duration / dt);
  w.firstStep = w.lastStep - std::lround(w.periods * period / dt);
  w.end = static_cast<double>(w.lastStep) * dt;
  w.start = static_cast<double>(w.firstStep) * dt;
  return w;
}

EnergyBalance energyBalance(ExcitationMode mode, const EnergyLedger& ledger,
                            const EnergyState& initial, const EnergyState& final) {
  EnergyBalance b;
  b.workIn = mode == ExcitationMode::Prescribed ? ledger.wallWork
                                                : ledger.supportWork + ledger.forceWork;
  b.storedChange = final.total() - initial.total();
  b.dissipated = ledger.normalDamping + ledger.friction + ledger.primaryDamping;
  b.residual = b.workIn - (b.storedChange + b.dissipated);
  // The contract's scale is the work put in. A run with none (no excitation) is measured
  // against the energy that moves instead: dissipated, or the initial kinetic and elastic
  // energy (gravity's zero is arbitrary, so it is no scale).
  const double moving = initial.translational + initial.rotational + initial.normalElastic +
                        initial.tangentialElastic + initial.primaryKinetic + initial.primarySpring;
  const double scale = b.workIn > 0.0 ? b.workIn : std::max({b.dissipated, moving, 1e-300});
  b.relativeError = std::abs(b.residual) / scale;
  return b;
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) hash = (hash ^ bytes[k]) * 1099511628211ULL;
  return hash;
}

std::uint64_t stateHash(const World& world) {
  const ParticleStore& p = world.particles();
  std::uint64_t hash = kFnvOffset;
  for (const Matrix3X* m : {&p.position, &p.velocity, &p.angularVelocity}) {
    hash = fnv1a(m->data(), sizeof(double) * static_cast<std::size_t>(m->size()), hash);
  }
  const double cavity[2] = {world.cavityPosition(), world.cavityVelocity()};
  return fnv1a(cavity, sizeof cavity, hash);
}

std::vector<long> frameSteps(const Scene& scene, double interval, double span) {
  const double dt = scene.time.step;
  const long last = std::lround(scene.time.duration / dt);
  std::vector<long> steps;
  const double start = std::max(0.0, scene.time.duration - span);
  // The span's end is a frame and its start is not, so frames of whole periods loop.
  for (long k = 1;; ++k) {
    const long step = std::lround((start + static_cast<double>(k) * interval) / dt);
    if (step > last) break;
    if (step >= 1 && (steps.empty() || step > steps.back())) steps.push_back(step);
  }
  return steps;
}

namespace {

// Welch over the window's samples, in segments of excitation.random.segment.
void addSpectra(const Scene& scene, const SpectrumSamples& samples, RunResult& r) {
  r.spectraInterval = static_cast<double>(samples.interval) * scene.time.step;
  const int segment = static_cast<int>(std::lround(scene.excitation.random.segment / r.spectraInterval));
  double sum = 0.0;
  for (const double u : samples.input) sum += u * u;
  if (!samples.input.empty()) r.inputRms = std::sqrt(sum / static_cast<double>(samples.input.size()));
  if (segment < 2 || static_cast<std::size_t>(segment) > samples.input.size()) return;
  r.spectra = welchTransfer(samples.input, samples.response, 1.0 / r.spectraInterval,
                            WelchSettings{segment, 0.5});
}

// The window's measurement of a fixed run: its r.m.s. over every step, the interval over its
// periods, the largest |x|, the walls' mean power.
void measureWindow(ExcitedRun& run, const MeasurementWindow& window, RunResult& r) {
  r.window = window;
  r.excitedSteps = r.window.lastStep;
  run.advanceTo(r.window.firstStep);
  // Period by period, for the interval; the window's r.m.s. is over all its steps.
  const int blocks = std::max(1, r.window.periods);
  const double blockSteps =
      static_cast<double>(r.window.lastStep - r.window.firstStep) / blocks;
  DisplacementBlock measured{r.window.firstStep, r.window.lastStep, 0.0, 0.0, 0.0};
  std::vector<double> meanSquares;
  for (int b = 1; b <= blocks; ++b) {
    const DisplacementBlock block =
        run.measureTo(r.window.firstStep + std::lround(b * blockSteps));
    if (b == 1) measured.wallWorkBefore = block.wallWorkBefore;
    measured.sumSquares += block.sumSquares;
    measured.maxAbs = std::max(measured.maxAbs, block.maxAbs);
    if (block.lastStep > block.firstStep) {
      meanSquares.push_back(block.sumSquares /
                            static_cast<double>(block.lastStep - block.firstStep));
    }
  }
  const long samples = r.window.lastStep - r.window.firstStep;
  r.rmsDisplacement =
      samples > 0 ? std::sqrt(measured.sumSquares / static_cast<double>(samples)) : 0.0;
  // The user chose the window: nothing is deleted. Blocks differ by a step at most, so the
  // window's r.m.s. and the blocks' may differ in the last digits; the interval holds both.
  r.rmsInterval = estimateRms(meanSquares, kConfidence, false);
  Interval& rms = r.rmsInterval.rms;
  rms.low = std::min(rms.low, r.rmsDisplacement);
  rms.high = std::max(rms.high, r.rmsDisplacement);
  rms.value = r.rmsDisplacement;
  r.maxDisplacement = measured.maxAbs;
  const double windowLength = r.window.end - r.window.start;
  r.powerInput = windowLength > 0.0
                     ? (run.world().ledger().wallWork - measured.wallWorkBefore) / windowLength
                     : 0.0;
}

}  // namespace

RunResult runSimulation(const Scene& scene, const FrameRecorder* recorder,
                        const SeriesRecorder* series, const RunCheckpoints* checkpoints) {
  RunStart start;
  if (scene.excitation.mode == ExcitationMode::Free) {
    start.cavityPosition = scene.primary.initialDisplacement;
    start.cavityVelocity = start.bedVelocityShift = scene.primary.initialVelocity;
  }
  start.recorder = recorder;
  start.series = series;
  start.checkpoints = checkpoints;
  const bool freeDecay = scene.excitation.mode == ExcitationMode::Free;
  const bool random = scene.excitation.signal == SignalKind::Random && !freeDecay;
  DecayTracker decay;
  SpectrumSamples spectra;
  const MeasurementWindow window = measurementWindow(scene);
  if (random) {
    spectra.after = window.firstStep;
    spectra.interval =
        std::max(1L, std::lround(scene.excitation.random.sampleInterval / scene.time.step));
  }
  if (freeDecay) start.decay = &decay;
  if (random) start.spectra = &spectra;
  RunResult result = driveRun(scene, start, [&](ExcitedRun& run, RunResult& r) {
    measureWindow(run, window, r);
  });
  if (freeDecay) result.decay = analyzeDecay(decay);
  if (random) addSpectra(scene, spectra, result);
  return result;
}

}  // namespace granudamp

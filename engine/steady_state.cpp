#include "steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <tuple>
#include <utility>

#include "run_driver.hpp"

namespace granudamp {

bool isPeriodic(std::span<const double> blockRms, const SteadyStateSettings& settings) {
  const std::size_t k = static_cast<std::size_t>(settings.blocks);
  if (k == 0 || blockRms.size() < 2 * k) return false;
  // Means of the last windows of k blocks, newest first.
  const auto windowMean = [&](std::size_t age) {
    const std::span<const double> w = blockRms.last((age + 1) * k).first(k);
    return std::accumulate(w.begin(), w.end(), 0.0) / static_cast<double>(k);
  };
  const double mean = windowMean(0);
  if (mean == 0.0) return true;  // at rest, and staying so
  const double allowed = settings.tolerance * mean;
  // Periodic: the standard error of the mean over the last two windows is within half the
  // tolerance (a chaotic response scatters its blocks far more).
  const std::span<const double> last = blockRms.last(2 * k);
  const double both = std::accumulate(last.begin(), last.end(), 0.0) / static_cast<double>(2 * k);
  double scatter = 0.0;
  for (const double r : last) scatter += (r - both) * (r - both);
  const double standardError = std::sqrt(scatter / static_cast<double>(2 * k - 1)) /
                               std::sqrt(static_cast<double>(2 * k));
  if (standardError > 0.5 * allowed) return false;
  // Settled: the two windows agree.
  const double change = mean - windowMean(1);
  if (std::abs(change) > allowed) return false;
  // A slow transient moves each window by little but the same way: where three windows
  // show it, the geometric tail of that trend is the change still to come.
  if (blockRms.size() >= 3 * k) {
    const double changeBefore = windowMean(1) - windowMean(2);
    if (change * changeBefore > 0.0) {
      const double ratio = std::min(change / changeBefore, 0.9);
      if (std::abs(change) * ratio / (1.0 - ratio) > allowed) return false;
    }
  }
  return true;
}

std::complex<double> bareResponse(const PrimarySystem& p, double frequency) {
  const double w = 2.0 * M_PI * frequency;
  return std::complex<double>(p.stiffness, p.damping * w) /
         std::complex<double>(p.stiffness - p.mass * w * w, p.damping * w);
}

bool startsOnClosedForm(const Scene& scene) {
  int particles = 0;
  for (const Species& s : scene.species) particles += s.count;
  return particles == 0 && scene.excitation.mode == ExcitationMode::Base;
}

std::pair<double, double> bareSteadyStateStart(const Scene& scene) {
  const std::complex<double> amplitude =
      scene.excitation.amplitude * bareResponse(scene.primary, scene.excitation.frequency);
  return {amplitude.imag(), 2.0 * M_PI * scene.excitation.frequency * amplitude.real()};
}

namespace {

// The result's measurement: the last settings.blocks blocks, converged or not.
void measureLastBlocks(std::span<const DisplacementBlock> blocks,
                       const SteadyStateSettings& settings, double dt, double wallWork,
                       RunResult& r) {
  const auto measured = blocks.last(
      std::min<std::size_t>(blocks.size(), static_cast<std::size_t>(settings.blocks)));
  double sumSquares = 0.0;
  for (const DisplacementBlock& b : measured) {
    sumSquares += b.sumSquares;
    r.maxDisplacement = std::max(r.maxDisplacement, b.maxAbs);
  }
  r.window.firstStep = measured.front().firstStep;
  r.window.lastStep = measured.back().lastStep;
  r.window.start = static_cast<double>(r.window.firstStep) * dt;
  r.window.end = static_cast<double>(r.window.lastStep) * dt;
  r.window.periods = static_cast<int>(measured.size()) * settings.blockPeriods;
  r.rmsDisplacement =
      std::sqrt(sumSquares / static_cast<double>(r.window.lastStep - r.window.firstStep));
  r.powerInput = (wallWork - measured.front().wallWorkBefore) / (r.window.end - r.window.start);
}

// Where a steady-state run starts: on the closed form, from a chain neighbour's end, or
// settled from the placement.
RunStart steadyStart(const Scene& scene, const ContinuationState* state) {
  RunStart start;
  start.state = state;
  start.settle = !state && !startsOnClosedForm(scene);
  if (startsOnClosedForm(scene)) {
    std::tie(start.cavityPosition, start.cavityVelocity) = bareSteadyStateStart(scene);
  } else if (state && scene.excitation.mode == ExcitationMode::Base) {
    start.cavityPosition = state->cavityPosition;
    start.cavityVelocity = state->cavityVelocity;
  }
  // A prescribed cavity starts at X = 0 on its own motion; a chain ends on whole periods,
  // where the particles last saw it there.
  return start;
}

}  // namespace

SteadyRun runSteadyState(const Scene& scene, const SteadyStateSettings& settings,
                         const ContinuationState* start) {
  SteadyRun out;
  out.run = driveRun(scene, steadyStart(scene, start), [&](ExcitedRun& run, RunResult& r) {
    const double dt = scene.time.step;
    const double blockTime = settings.blockPeriods / scene.excitation.frequency;
    const int maxBlocks = std::max(
        2 * settings.blocks, static_cast<int>(std::floor(settings.maxTime / blockTime + 1e-9)));
    std::vector<DisplacementBlock> blocks;
    for (int b = 1; b <= maxBlocks && !out.converged; ++b) {
      const DisplacementBlock& block =
          blocks.emplace_back(run.measureTo(std::lround(b * blockTime / dt)));
      out.blockRms.push_back(
          std::sqrt(block.sumSquares / static_cast<double>(block.lastStep - block.firstStep)));
      out.converged = isPeriodic(out.blockRms, settings);
    }
    measureLastBlocks(blocks, settings, dt, run.world().ledger().wallWork, r);
    r.excitedSteps = run.stepsDone();
    out.excitedTime = static_cast<double>(run.stepsDone()) * dt;
    out.end = captureContinuation(run.world());
  });
  return out;
}

}  // namespace granudamp

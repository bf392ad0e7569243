#include "steady_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "placement.hpp"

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

namespace {

constexpr std::uint32_t kStateMagic = 0x53434447;  // "GDCS"
constexpr std::uint32_t kStateVersion = 1;

void apply(const ContinuationState& state, ParticleStore& particles) {
  const int n = particles.size();
  if (state.position.size() != static_cast<std::size_t>(3 * n)) {
    throw std::invalid_argument("continuation state holds " +
                                std::to_string(state.position.size() / 3) +
                                " particles, the scene " + std::to_string(n));
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t at = 3 * static_cast<std::size_t>(particles.id[i]);
    for (int a = 0; a < 3; ++a) {
      particles.position(a, i) = state.position[at + a];
      particles.velocity(a, i) = state.velocity[at + a];
      particles.angularVelocity(a, i) = state.angularVelocity[at + a];
    }
  }
}

ContinuationState capture(const World& world) {
  const ParticleStore& p = world.particles();
  const std::size_t n = static_cast<std::size_t>(p.size());
  ContinuationState s;
  s.position.resize(3 * n);
  s.velocity.resize(3 * n);
  s.angularVelocity.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t at = 3 * static_cast<std::size_t>(p.id[i]);
    const int col = static_cast<int>(i);
    for (int a = 0; a < 3; ++a) {
      s.position[at + a] = p.position(a, col) - (a == 0 ? world.cavityPosition() : 0.0);
      s.velocity[at + a] = p.velocity(a, col);
      s.angularVelocity[at + a] = p.angularVelocity(a, col);
    }
  }
  s.cavityPosition = world.cavityPosition();
  s.cavityVelocity = world.cavityVelocity();
  return s;
}

}  // namespace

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

std::vector<unsigned char> ContinuationState::toBytes() const {
  const std::uint32_t header[3] = {kStateMagic, kStateVersion,
                                   static_cast<std::uint32_t>(position.size() / 3)};
  std::vector<unsigned char> bytes(sizeof header + sizeof(double) * (2 + 3 * position.size()));
  unsigned char* out = bytes.data();
  const auto put = [&out](const void* data, std::size_t size) {
    std::memcpy(out, data, size);
    out += size;
  };
  put(header, sizeof header);
  const double cavity[2] = {cavityPosition, cavityVelocity};
  put(cavity, sizeof cavity);
  for (const std::vector<double>* v : {&position, &velocity, &angularVelocity}) {
    put(v->data(), sizeof(double) * v->size());
  }
  return bytes;
}

ContinuationState ContinuationState::fromBytes(std::span<const unsigned char> bytes) {
  std::uint32_t header[3];
  if (bytes.size() < sizeof header) throw std::invalid_argument("continuation state truncated");
  std::memcpy(header, bytes.data(), sizeof header);
  if (header[0] != kStateMagic || header[1] != kStateVersion) {
    throw std::invalid_argument("not a continuation state of this version");
  }
  const std::size_t values = 3 * static_cast<std::size_t>(header[2]);
  if (bytes.size() != sizeof header + sizeof(double) * (2 + 3 * values)) {
    throw std::invalid_argument("continuation state truncated");
  }
  const unsigned char* in = bytes.data() + sizeof header;
  const auto take = [&in](void* data, std::size_t size) {
    std::memcpy(data, in, size);
    in += size;
  };
  ContinuationState s;
  double cavity[2];
  take(cavity, sizeof cavity);
  s.cavityPosition = cavity[0];
  s.cavityVelocity = cavity[1];
  for (std::vector<double>* v : {&s.position, &s.velocity, &s.angularVelocity}) {
    v->resize(values);
    take(v->data(), sizeof(double) * values);
  }
  return s;
}

SteadyRun runSteadyState(const Scene& scene, const SteadyStateSettings& settings,
                         const ContinuationState* start) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point begin = Clock::now();
  ParticleStore particles = placeParticles(scene);
  if (start) apply(*start, particles);
  World world(scene, std::move(particles));
  SteadyRun out;
  RunResult& r = out.run;
  r.particleCount = world.particles().size();
  r.timeStep = scene.time.step;
  if (startsOnClosedForm(scene)) {
    const auto [x0, v0] = bareSteadyStateStart(scene);
    world.setDrive(CavityDrive::Coupled, x0, v0);
  } else if (start && scene.excitation.mode == ExcitationMode::Base) {
    world.setDrive(CavityDrive::Coupled, start->cavityPosition, start->cavityVelocity);
  } else if (start) {
    // A prescribed cavity starts at X = 0 on its own motion; a chain ends on whole
    // periods, where the particles last saw it there.
    world.setDrive(CavityDrive::Harmonic);
  }
  r.initialEnergy = world.energyState();
  if (!start && !startsOnClosedForm(scene)) {
    settle(scene, world, r);
    world.setDrive(excitedDrive(scene));
  }
  const Clock::time_point excitedStart = Clock::now();

  const double dt = scene.time.step;
  const double blockTime = settings.blockPeriods / scene.excitation.frequency;
  const int maxBlocks = std::max(2 * settings.blocks,
                                 static_cast<int>(std::floor(settings.maxTime / blockTime + 1e-9)));
  struct Block {
    long firstStep, lastStep;  // steps (firstStep, lastStep] of the excitation
    double sumSquares, maxAbs, wallWorkBefore;
  };
  std::vector<Block> blocks;
  long step = 0;
  for (int b = 1; b <= maxBlocks; ++b) {
    Block block{step, std::lround(b * blockTime / dt), 0.0, 0.0, world.ledger().wallWork};
    for (; step < block.lastStep; ++step) {
      world.step();
      const double x = world.cavityPosition();
      block.sumSquares += x * x;
      block.maxAbs = std::max(block.maxAbs, std::abs(x));
    }
    blocks.push_back(block);
    out.blockRms.push_back(
        std::sqrt(block.sumSquares / static_cast<double>(block.lastStep - block.firstStep)));
    if (isPeriodic(out.blockRms, settings)) {
      out.converged = true;
      break;
    }
  }
  const Clock::time_point end = Clock::now();

  // The measurement: the last `blocks` blocks, converged or not.
  const auto measured = std::span<const Block>(blocks).last(
      std::min<std::size_t>(blocks.size(), static_cast<std::size_t>(settings.blocks)));
  double sumSquares = 0.0;
  for (const Block& b : measured) {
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
  r.powerInput = (world.ledger().wallWork - measured.front().wallWorkBefore) /
                 (r.window.end - r.window.start);
  r.excitedSteps = step;
  out.excitedTime = static_cast<double>(step) * dt;
  out.end = capture(world);
  summarizeRun(scene, world, std::chrono::duration<double>(end - begin).count(),
               std::chrono::duration<double>(end - excitedStart).count(), r);
  return out;
}

}  // namespace granudamp

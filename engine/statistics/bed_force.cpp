#include "bed_force.hpp"

#include <algorithm>
#include <cmath>

namespace granudamp {

BedForceBlock resolveBlock(const BedForceSums& sums, double wallWorkBefore, long steps, double dt,
                           double amplitude, double frequency) {
  const double w = 2.0 * M_PI * frequency;
  const double n = static_cast<double>(steps);
  const double sinPart = 2.0 * sums.sinSum / n, cosPart = 2.0 * sums.cosSum / n;
  const double mean = sums.sum / n;
  const double variance = std::max(0.0, sums.squares / n - mean * mean);
  const double fundamental = 0.5 * (sinPart * sinPart + cosPart * cosPart);
  BedForceBlock b;
  b.effectiveMass = sinPart / (amplitude * w * w);
  b.effectiveDamping = -cosPart / (amplitude * w);
  b.power = (sums.wallWorkAfter - wallWorkBefore) / (n * dt);
  b.dissipatedPower = (sums.dissipatedAfter - sums.dissipatedBefore) / (n * dt);
  b.harmonicShare = variance > 0.0 ? std::sqrt(std::max(0.0, 1.0 - fundamental / variance)) : 0.0;
  return b;
}

namespace {

template <class Field>
std::vector<double> series(std::span<const BedForceBlock> blocks, Field field) {
  std::vector<double> out;
  out.reserve(blocks.size());
  for (const BedForceBlock& b : blocks) out.push_back(b.*field);
  return out;
}

bool withinBand(std::span<const double> kept, double mean, double tolerance) {
  return std::all_of(kept.begin(), kept.end(),
                     [&](double v) { return std::abs(v - mean) <= tolerance; });
}

void widenToBand(Interval& interval, std::span<const double> kept) {
  const auto [lowest, highest] = std::minmax_element(kept.begin(), kept.end());
  interval.low = std::min(interval.low, *lowest);
  interval.high = std::max(interval.high, *highest);
}

}  // namespace

BedForceEstimate estimateBedForce(std::span<const BedForceBlock> blocks, double amplitude,
                                  double frequency, double confidence) {
  BedForceEstimate e;
  const std::vector<double> mass = series(blocks, &BedForceBlock::effectiveMass);
  const std::vector<double> damping = series(blocks, &BedForceBlock::effectiveDamping);
  const Truncation massCut = mserTruncation(mass), dampingCut = mserTruncation(damping);
  e.blocksDeleted = std::max(massCut.deleted, dampingCut.deleted);
  e.warmupEnded = massCut.warmupEnded && dampingCut.warmupEnded;
  const auto kept = [&](const std::vector<double>& s) {
    return std::span<const double>(s).subspan(static_cast<std::size_t>(e.blocksDeleted));
  };
  const MeanInterval m = batchMeansInterval(kept(mass), confidence);
  const MeanInterval c = batchMeansInterval(kept(damping), confidence);
  const std::vector<double> power = series(blocks, &BedForceBlock::power);
  const std::vector<double> share = series(blocks, &BedForceBlock::harmonicShare);
  const std::vector<double> dissipated = series(blocks, &BedForceBlock::dissipatedPower);
  e.effectiveMass = m.mean;
  e.effectiveDamping = c.mean;
  e.power = batchMeansInterval(kept(power), confidence).mean;
  e.harmonicShare = batchMeansInterval(kept(share), confidence).mean;
  const auto keptDissipated = kept(dissipated);
  for (const double d : keptDissipated) e.dissipatedPower += d;
  if (!keptDissipated.empty()) e.dissipatedPower /= static_cast<double>(keptDissipated.size());
  e.blocksUsed = m.used;
  e.independentBatches = m.independentBatches && c.independentBatches;
  e.stationary = m.stationary && c.stationary;
  const double w = 2.0 * M_PI * frequency;
  e.forceAmplitude = std::hypot(m.mean.value * amplitude * w * w, c.mean.value * amplitude * w);
  e.lossFactor = m.mean.value != 0.0 ? c.mean.value / (m.mean.value * w) : NAN;
  return e;
}

bool bedForcePrecise(BedForceEstimate& e, std::span<const BedForceBlock> blocks,
                     double amplitude, double frequency, double precision, int minBlocks) {
  if (e.blocksUsed < minBlocks) return false;
  const double w = 2.0 * M_PI * frequency;
  const double tolerance = precision * e.forceAmplitude;
  const double massTolerance = tolerance / (amplitude * w * w);
  const double dampingTolerance = tolerance / (amplitude * w);
  if (e.warmupEnded && e.independentBatches && e.stationary &&
      e.effectiveMass.halfWidth() <= massTolerance &&
      e.effectiveDamping.halfWidth() <= dampingTolerance) {
    return true;
  }
  const auto keptBlocks = blocks.subspan(static_cast<std::size_t>(e.blocksDeleted));
  const std::vector<double> mass = series(keptBlocks, &BedForceBlock::effectiveMass);
  const std::vector<double> damping = series(keptBlocks, &BedForceBlock::effectiveDamping);
  if (!withinBand(mass, e.effectiveMass.value, massTolerance) ||
      !withinBand(damping, e.effectiveDamping.value, dampingTolerance)) {
    return false;
  }
  widenToBand(e.effectiveMass, mass);
  widenToBand(e.effectiveDamping, damping);
  widenToBand(e.power, series(keptBlocks, &BedForceBlock::power));
  widenToBand(e.harmonicShare, series(keptBlocks, &BedForceBlock::harmonicShare));
  e.band = true;
  return true;
}

}  // namespace granudamp

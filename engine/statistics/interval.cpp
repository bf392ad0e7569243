#include "interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "distributions.hpp"

namespace granudamp {

double Interval::relativeHalfWidth() const {
  return value != 0.0 ? halfWidth() / std::abs(value) : 0.0;
}

std::string confidenceLabel(double confidence) {
  std::ostringstream label;
  const double percent = 100.0 * confidence;
  if (std::abs(percent - std::round(percent)) < 1e-9) {
    label << static_cast<long>(std::round(percent));
  } else {
    label << percent;
  }
  label << '%';
  return label.str();
}

double standardError(const Interval& x) {
  return x.exists() ? x.halfWidth() / twoSidedQuantile(x.confidence, x.dof) : 0.0;
}

PooledStarts poolStarts(std::span<const Interval> starts) {
  PooledStarts out;
  if (starts.empty()) return out;
  Interval& pooled = out.interval;
  pooled.confidence = starts.front().confidence;
  const double s = static_cast<double>(starts.size());
  double variance = 0.0, dofDenominator = 0.0, highestLow = -INFINITY, lowestHigh = INFINITY;
  double lowest = INFINITY, highest = -INFINITY, fewestDof = INFINITY;
  for (const Interval& m : starts) {
    pooled.value += m.value / s;
    if (m.exists()) {
      const double se = standardError(m) / s;
      variance += se * se;
      dofDenominator += se * se * se * se / m.dof;
      fewestDof = std::min(fewestDof, m.dof);
    }
    highestLow = std::max(highestLow, m.low);
    lowestHigh = std::min(lowestHigh, m.high);
    lowest = std::min(lowest, m.low);
    highest = std::max(highest, m.high);
  }
  out.disagree = starts.size() > 1 && highestLow > lowestHigh;
  if (out.disagree) {
    pooled.low = lowest;
    pooled.high = highest;
    pooled.dof = fewestDof;
    return out;
  }
  // Welch-Satterthwaite degrees of freedom, rounded down (conservative); the 1e-9 keeps a
  // whole number that rounding left a hair below it (one start of k batches: k - 1).
  pooled.dof = dofDenominator > 0.0
                   ? std::max(1.0, std::floor(variance * variance / dofDenominator + 1e-9))
                   : 1.0;
  const double half = twoSidedQuantile(pooled.confidence, pooled.dof) * std::sqrt(variance);
  pooled.low = pooled.value - half;
  pooled.high = pooled.value + half;
  for (const Interval& m : starts) {
    pooled.low = std::min(pooled.low, m.value);
    pooled.high = std::max(pooled.high, m.value);
  }
  return out;
}

PooledStarts poolRmsStarts(std::span<const Interval> startsRms) {
  std::vector<Interval> meanSquares(startsRms.begin(), startsRms.end());
  for (Interval& m : meanSquares) {
    const double square = m.value * m.value, high = m.high * m.high;
    m.low = m.low > 0.0 ? m.low * m.low : 2.0 * square - high;
    m.value = square;
    m.high = high;
  }
  PooledStarts pooled = poolStarts(meanSquares);
  Interval& p = pooled.interval;
  p.value = std::sqrt(std::max(0.0, p.value));
  p.low = std::sqrt(std::max(0.0, p.low));
  p.high = std::sqrt(std::max(0.0, p.high));
  return pooled;
}

Interval maximumHull(std::span<const Interval> estimates) {
  Interval hull{-INFINITY, -INFINITY, -INFINITY, kConfidence, INFINITY};
  const Interval* lowEnd = nullptr;
  const Interval* highEnd = nullptr;
  for (const Interval& e : estimates) {
    hull.value = std::max(hull.value, e.value);
    if (!lowEnd || e.low > lowEnd->low) lowEnd = &e;
    if (!highEnd || e.high > highEnd->high) highEnd = &e;
  }
  if (!lowEnd) return Interval{};
  hull.low = lowEnd->low;
  hull.high = highEnd->high;
  hull.confidence = lowEnd->confidence;
  hull.dof = std::min(lowEnd->dof, highEnd->dof);
  return hull;
}

Interval bandRms(std::span<const double> frequencies, std::span<const Interval> rms) {
  // B^2 = sum w_i y_i^2 / W; dB/dy_i = w_i y_i / (W B).
  double weightSum = 0.0, meanSquare = 0.0, variance = 0.0, dofDenominator = 0.0;
  std::vector<double> weights(frequencies.size(), 0.0);
  for (std::size_t i = 0; i + 1 < frequencies.size(); ++i) {
    const double half = 0.5 * (frequencies[i + 1] - frequencies[i]);
    weights[i] += half;
    weights[i + 1] += half;
    weightSum += 2.0 * half;
  }
  for (std::size_t i = 0; i < rms.size(); ++i) meanSquare += weights[i] * rms[i].value * rms[i].value;
  Interval band;
  band.value = std::sqrt(meanSquare / weightSum);
  band.confidence = rms.empty() ? kConfidence : rms.front().confidence;
  for (std::size_t i = 0; i < rms.size(); ++i) {
    if (!rms[i].exists()) continue;
    const double slope = weights[i] * rms[i].value / (weightSum * band.value);
    const double term = slope * slope * standardError(rms[i]) * standardError(rms[i]);
    variance += term;
    dofDenominator += term * term / rms[i].dof;
  }
  // Points of infinite dof add nothing to the denominator: all of them, an infinite dof.
  if (variance > 0.0) {
    band.dof = dofDenominator > 0.0 ? variance * variance / dofDenominator : INFINITY;
  }
  const double halfWidth =
      band.exists() ? twoSidedQuantile(band.confidence, band.dof) * std::sqrt(variance) : 0.0;
  band.low = band.value - halfWidth;
  band.high = band.value + halfWidth;
  return band;
}

double differenceHalfWidth(double halfWidthA, double halfWidthB) {
  return std::hypot(halfWidthA, halfWidthB);
}

}  // namespace granudamp

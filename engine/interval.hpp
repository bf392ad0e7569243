#pragma once
// A value and its confidence interval: what every estimate the tool reports is. An estimate
// with too few observations for a spread (fewer than two batches, one start) has no interval
// (dof 0): reports print none (null in JSON, no error bar), never a zero-width one that
// would read as exact.
#include <string>

namespace granudamp {

// The confidence level of every interval a run reports unless a study asks for another.
inline constexpr double kConfidence = 0.95;

struct Interval {
  double value = 0.0;
  double low = 0.0, high = 0.0;  // the value itself when there is no interval
  double confidence = kConfidence;
  // Degrees of freedom of the t (or Welch) quantile behind [low, high]: 0 when there is no
  // interval; a band or a hull with no distribution behind it counts as infinite.
  double dof = 0.0;

  bool exists() const { return dof > 0.0; }
  double halfWidth() const { return 0.5 * (high - low); }
  // Half-width over |value|; 0 for a value of 0 (a system at rest is known exactly).
  double relativeHalfWidth() const;
  bool contains(double x) const { return low <= x && x <= high; }
  bool disjointFrom(const Interval& other) const { return high < other.low || other.high < low; }
};

// No interval: the value alone.
inline Interval pointValue(double value, double confidence = kConfidence) {
  return Interval{value, value, value, confidence, 0.0};
}

// "95%": how a label names a confidence level (whole per cents unless the level needs more).
std::string confidenceLabel(double confidence);

}  // namespace granudamp

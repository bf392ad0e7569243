#pragma once
// A value and its confidence interval, what every estimate the tool reports is, and every way
// the tool combines intervals (starts pooled, a maximum's hull, a band's r.m.s., a
// difference). The estimators of a series are in output_analysis.hpp, the distributions in
// distributions.hpp: the three are the statistics module. An estimate
// with too few observations for a spread (fewer than two batches, one start) has no interval
// (dof 0): reports print none (null in JSON, no error bar), never a zero-width one that
// would read as exact.
#include <span>
#include <string>
#include <vector>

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

// The standard error behind an interval: its half-width over its own quantile (t's at its
// dof; the normal's for an infinite dof). 0 without an interval.
double standardError(const Interval& x);

// Estimates of one quantity from independent starts, pooled: the mean of their values; an
// interval from their combined standard errors (Welch-Satterthwaite degrees of freedom, at
// the first start's confidence), widened to hold every start's value; `disagree` when two
// starts' own intervals are disjoint, and then the interval is the hull of all the starts'
// intervals (the value depends on the state the damper sits in, which one run's interval
// cannot say), of the smallest dof among them.
struct PooledStarts {
  Interval interval;
  bool disagree = false;
};
PooledStarts poolStarts(std::span<const Interval> starts);

// Starts' r.m.s. estimates pooled. Each start's interval is the square root of its mean
// square's, which is symmetric where the root's is not, so the starts are pooled on the
// mean-square scale (poolStarts) and the root taken after: the value is the root of the
// mean of the starts' mean squares, the r.m.s. of all their blocks. A low end that the root
// clipped at 0 is restored from the high end (the mean square's interval is symmetric).
PooledStarts poolRmsStarts(std::span<const Interval> startsRms);

// Where the largest of several estimates lies: [largest low end, largest high end], the true
// maximum among them is in it when each interval holds its own value. The value is the
// largest estimate; the dof the smallest of the intervals that set the ends (no distribution
// is behind a hull: its standard error, read at that dof, errs wide). `mayBeLargest` tells the
// estimates the intervals cannot rule out: whose high end is above the hull's low end.
Interval maximumHull(std::span<const Interval> estimates);
inline bool mayBeLargest(const Interval& estimate, const Interval& hull) {
  return estimate.high > hull.low;
}

// The r.m.s. over a band from its points' r.m.s. (increasing frequency, at least two): the
// square root of the mean square over the band by the trapezoid rule, as if the excitation
// frequency were spread evenly over it. Its interval from the points' own standard errors
// (independent normal errors) propagated to first order, at Welch-Satterthwaite's dof.
Interval bandRms(std::span<const double> frequencies, std::span<const Interval> rms);

// The uncertainty of a difference of two estimates, each known by its half-width: the
// half-widths in quadrature. Estimates from the same seeds may be correlated; quadrature then
// overstates the difference's uncertainty (errs on the safe side).
double differenceHalfWidth(double halfWidthA, double halfWidthB);

}  // namespace granudamp

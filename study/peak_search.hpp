#pragma once
// The maximum of a response over frequency: a coarse pass, then a golden-section search in
// the bracket around the coarse maximum. Only evaluated points are reported, so the peak is
// always a simulated point.
#include <functional>
#include <span>

namespace granudamp {

struct PeakSearchResult {
  double frequency = 0.0;  // Hz, of the largest value evaluated
  double value = 0.0;
  bool bracketed = false;  // false: the coarse maximum is at an end of the range, not refined
  // Hz, where the maximum lies: the search's last bracket; unbracketed, the coarse
  // neighbours of the end it lies at.
  double bracketLow = 0.0, bracketHigh = 0.0;
  int evaluations = 0;
};

// Evaluates `response` at each coarse frequency in the order given (a sweep up or down),
// then, when the
// maximum is inside, narrows the bracket [f(i-1), f(i+1)] by golden sections until it is at
// most `tolerance` wide.
PeakSearchResult findPeak(std::span<const double> coarse, double tolerance,
                          const std::function<double(double)>& response);

// Evaluations the refinement needs from a bracket of `width` (for progress estimates).
int refinementEvaluations(double width, double tolerance);

}  // namespace granudamp

#pragma once
// The maximum of a response over frequency: a coarse pass, then a golden-section search in
// the bracket around the coarse maximum. Only evaluated points are reported, so the peak is
// always a simulated point. Each value comes with its confidence interval, and a noisy
// maximum is not a maximum: every point whose interval reaches the best one's may be the
// peak, and the peak's frequency and value intervals hold them all.
#include <cmath>
#include <functional>
#include <span>

#include "interval.hpp"

namespace granudamp {

struct PeakSearchResult {
  double frequency = 0.0;  // Hz, of the largest value evaluated
  // The largest value evaluated, and where the maximum lies: the points' maximumHull.
  Interval value;
  bool bracketed = false;  // false: the coarse maximum is at an end of the range, not refined
  // Hz, where the maximum lies: the search's last bracket (unbracketed, the coarse
  // neighbours of the end it lies at), widened to every candidate. Empty `coarse`: all zero.
  double bracketLow = 0.0, bracketHigh = 0.0;
  // The best point and every point whose interval reaches above the hull's low end
  // (mayBeLargest): those the intervals cannot tell from the maximum. The last bracket's own probes
  // are usually among them (they lie within the tolerance of the best).
  int candidates = 1;
  // A candidate lies outside the search's last bracket: the intervals, not the tolerance,
  // limit where the peak is known to be.
  bool widened = false;
  // The relative precision at which every other candidate's interval would part from the
  // best's: the smallest |a - b| / (a + b) of their values (1 with one candidate).
  double runnerUp = 1.0;
  int evaluations = 0;
  int coarseEvaluations = 0;  // of them, the coarse pass's (or the window's), the first ones
};

// Evaluates `response` at each coarse frequency in the order given (a sweep up or down),
// then, when the maximum is inside, narrows the bracket [f(i-1), f(i+1)] by golden sections
// until it is at most `tolerance` wide. The search follows the estimates (its best guess);
// the intervals decide what is reported.
//
// With a finite `start` (Hz, where the peak is expected: a neighbouring design's peak), the
// coarse pass is a window instead: `start` and a point either side, spaced half the coarse
// pass's mean step (kept inside the range), widened a spacing at a time while the window's
// largest value is at an edge that is not the range's end. It brackets the maximum in half
// the width the whole pass would, unless the response has a second, larger maximum outside.
PeakSearchResult findPeak(std::span<const double> coarse, double tolerance,
                          const std::function<Interval(double)>& response,
                          double start = NAN);

// Evaluations the refinement needs from a bracket of `width` (for progress estimates).
int refinementEvaluations(double width, double tolerance);

}  // namespace granudamp

#include "peak_search.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace granudamp {

namespace {
constexpr double kGolden = 0.38196601125010515;  // (3 - sqrt 5) / 2

struct Evaluated {
  double frequency;
  Interval estimate;
};

// The value and frequency intervals from every point evaluated; `best` is the reported one.
void widenToCandidates(const std::vector<Evaluated>& points, std::size_t best,
                       PeakSearchResult& result) {
  std::vector<Interval> estimates;
  for (const Evaluated& p : points) estimates.push_back(p.estimate);
  result.value = maximumHull(estimates);
  const double searchLow = result.bracketLow, searchHigh = result.bracketHigh;
  result.candidates = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Evaluated& p = points[k];
    if (k != best && !mayBeLargest(p.estimate, result.value)) continue;
    ++result.candidates;
    const double sum = p.estimate.value + points[best].estimate.value;
    if (k != best && sum > 0.0) {
      result.runnerUp =
          std::min(result.runnerUp, std::abs(points[best].estimate.value - p.estimate.value) / sum);
    }
    result.bracketLow = std::min(result.bracketLow, p.frequency);
    result.bracketHigh = std::max(result.bracketHigh, p.frequency);
  }
  result.widened = result.bracketLow < searchLow || result.bracketHigh > searchHigh;
}
}  // namespace

int refinementEvaluations(double width, double tolerance) {
  // A bracket with its best point in the middle shrinks by about 1 - kGolden per step.
  if (width <= tolerance) return 0;
  return static_cast<int>(std::ceil(std::log(tolerance / width) / std::log(1.0 - kGolden)));
}

namespace {

using Response = std::function<Interval(double)>;

// The first of the largest estimates (the coarse pass's order decides a tie).
std::size_t largest(const std::vector<Evaluated>& points) {
  return static_cast<std::size_t>(
      std::max_element(points.begin(), points.end(),
                       [](const Evaluated& a, const Evaluated& b) {
                         return a.estimate.value < b.estimate.value;
                       }) -
      points.begin());
}

// The window around `start`, in increasing frequency: `start` and a point either side,
// spaced half the coarse pass's mean step (so the bracket it leaves is half as wide), widened
// a spacing at a time while its largest value is at an edge that is not the range's end.
std::vector<Evaluated> windowPass(std::span<const double> coarse, double start,
                                  const Response& response) {
  const auto [lowest, highest] = std::minmax_element(coarse.begin(), coarse.end());
  const double rangeLow = *lowest, rangeHigh = *highest;
  const double spacing = 0.5 * (rangeHigh - rangeLow) / static_cast<double>(coarse.size() - 1);
  const double centre = std::clamp(start, rangeLow + spacing, rangeHigh - spacing);
  std::vector<Evaluated> points;
  for (const double f : {centre - spacing, centre, centre + spacing}) {
    points.push_back({f, response(f)});
  }
  for (;;) {
    const std::size_t at = largest(points);
    if (at == 0 && points.front().frequency > rangeLow) {
      const double f = std::max(points.front().frequency - spacing, rangeLow);
      points.insert(points.begin(), Evaluated{f, response(f)});
    } else if (at + 1 == points.size() && points.back().frequency < rangeHigh) {
      const double f = std::min(points.back().frequency + spacing, rangeHigh);
      points.push_back(Evaluated{f, response(f)});
    } else {
      return points;
    }
  }
}

// Golden sections of the bracket around points[best] (its neighbours in frequency) until it
// is at most `tolerance` wide; the probes are appended, `best` follows the largest estimate.
void refine(std::vector<Evaluated>& points, std::size_t& best, double tolerance,
            const Response& response, PeakSearchResult& result) {
  // Bracket low < middle < high with the middle's value the largest seen.
  double low = points[best - 1].frequency, middle = points[best].frequency;
  double high = points[best + 1].frequency;
  while (high - low > tolerance) {
    const bool upper = high - middle > middle - low;
    const double probe =
        upper ? middle + kGolden * (high - middle) : middle - kGolden * (middle - low);
    points.push_back({probe, response(probe)});
    ++result.evaluations;
    if (points.back().estimate.value > points[best].estimate.value) {
      (upper ? low : high) = middle;
      middle = probe;
      best = points.size() - 1;
    } else {
      (upper ? high : low) = probe;
    }
  }
  result.bracketLow = low;
  result.bracketHigh = high;
}

}  // namespace

PeakSearchResult findPeak(std::span<const double> coarse, double tolerance,
                          const Response& response, double start) {
  PeakSearchResult result;
  if (coarse.empty()) return result;
  std::vector<Evaluated> points;  // coarse ones sorted by frequency, then refinements
  if (std::isnan(start) || coarse.size() < 3) {
    for (const double f : coarse) points.push_back({f, response(f)});
    std::sort(points.begin(), points.end(),
              [](const Evaluated& a, const Evaluated& b) { return a.frequency < b.frequency; });
  } else {
    points = windowPass(coarse, start, response);
  }
  result.coarseEvaluations = static_cast<int>(points.size());
  result.evaluations = static_cast<int>(points.size());
  std::size_t best = largest(points);
  result.bracketLow = points[best == 0 ? 0 : best - 1].frequency;
  result.bracketHigh = points[std::min(best + 1, points.size() - 1)].frequency;
  result.bracketed = best != 0 && best + 1 != points.size();
  if (result.bracketed) refine(points, best, tolerance, response, result);
  result.frequency = points[best].frequency;
  widenToCandidates(points, best, result);
  return result;
}

}  // namespace granudamp

#include "peak_search.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace granudamp {

namespace {
constexpr double kGolden = 0.38196601125010515;  // (3 - sqrt 5) / 2
}

int refinementEvaluations(double width, double tolerance) {
  // A bracket with its best point in the middle shrinks by about 1 - kGolden per step.
  if (width <= tolerance) return 0;
  return static_cast<int>(std::ceil(std::log(tolerance / width) / std::log(1.0 - kGolden)));
}

PeakSearchResult findPeak(std::span<const double> coarse, double tolerance,
                          const std::function<double(double)>& response) {
  PeakSearchResult result;
  std::vector<std::pair<double, double>> points;  // (frequency, value), then sorted
  for (const double f : coarse) points.emplace_back(f, response(f));
  result.evaluations = static_cast<int>(coarse.size());
  std::sort(points.begin(), points.end());
  const std::size_t best = static_cast<std::size_t>(
      std::max_element(points.begin(), points.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; }) -
      points.begin());
  result.frequency = points[best].first;
  result.value = points[best].second;
  result.bracketLow = points[best == 0 ? 0 : best - 1].first;
  result.bracketHigh = points[std::min(best + 1, points.size() - 1)].first;
  if (best == 0 || best + 1 == points.size()) return result;
  result.bracketed = true;

  // Bracket low < middle < high with f(middle) the largest seen.
  double low = points[best - 1].first, middle = points[best].first;
  double high = points[best + 1].first, atMiddle = points[best].second;
  while (high - low > tolerance) {
    const bool upper = high - middle > middle - low;
    const double probe = upper ? middle + kGolden * (high - middle)
                               : middle - kGolden * (middle - low);
    const double atProbe = response(probe);
    ++result.evaluations;
    if (atProbe > atMiddle) {
      (upper ? low : high) = middle;
      middle = probe;
      atMiddle = atProbe;
    } else {
      (upper ? high : low) = probe;
    }
  }
  result.frequency = middle;
  result.value = atMiddle;
  result.bracketLow = low;
  result.bracketHigh = high;
  return result;
}

}  // namespace granudamp

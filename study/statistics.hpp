#pragma once
// Small statistics over a series of values, shared by the fidelity ladders and the findings.
#include <cmath>
#include <cstddef>
#include <vector>

namespace granudamp {

// The arithmetic mean, summed in order; 0 for no values.
inline double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// The index of the first largest value; a NaN never wins (0 for no values).
inline std::size_t argMax(const std::vector<double>& v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] > v[best] || std::isnan(v[best])) best = i;
  }
  return best;
}

// The index of the first smallest value; a NaN never wins (0 for no values).
inline std::size_t argMin(const std::vector<double>& v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] < v[best] || std::isnan(v[best])) best = i;
  }
  return best;
}

}  // namespace granudamp

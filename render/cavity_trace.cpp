#include "cavity_trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace granudamp {

namespace {

// The t and x columns of the time series' rows within [from, to], up to its first row that
// is not two numbers (a file cut mid-row), starting at `from` and ending at `to` themselves,
// interpolated from the rows around them, when no row falls there; false when there is no
// file or it is not one.
bool readRows(const std::filesystem::path& path, double from, double to, double tolerance,
              CavityTrace& trace) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line.rfind("t,x,", 0) != 0) return false;
  double beforeTime = 0.0, beforeX = 0.0;
  bool before = false;
  while (std::getline(in, line)) {
    char* end = nullptr;
    const double t = std::strtod(line.c_str(), &end);
    if (*end != ',') break;
    const char* x = end + 1;
    const double displacement = std::strtod(x, &end);
    if (end == x) break;
    const auto between = [&](double at) {
      trace.time.push_back(at);
      trace.displacement.push_back(beforeX +
                                   (at - beforeTime) / (t - beforeTime) * (displacement - beforeX));
    };
    if (t > to + tolerance) {
      if (before && beforeTime < to - tolerance) between(to);
      break;
    }
    if (t >= from - tolerance) {
      if (trace.time.empty() && before && t > from + tolerance) between(from);
      trace.time.push_back(t);
      trace.displacement.push_back(displacement);
    }
    before = true;
    beforeTime = t;
    beforeX = displacement;
  }
  return true;
}

// The trace's displacement at time t, linear between its samples; NaN outside them.
double interpolate(const CavityTrace& trace, double t, double tolerance) {
  const auto after = std::lower_bound(trace.time.begin(), trace.time.end(), t - tolerance);
  if (after == trace.time.end()) return std::nan("");
  const std::size_t k = static_cast<std::size_t>(after - trace.time.begin());
  if (trace.time[k] <= t + tolerance) return trace.displacement[k];  // a sample at t
  if (k == 0) return std::nan("");
  const double f = (t - trace.time[k - 1]) / (trace.time[k] - trace.time[k - 1]);
  return trace.displacement[k - 1] + f * (trace.displacement[k] - trace.displacement[k - 1]);
}

double largestMagnitude(const std::vector<double>& values) {
  double largest = 0.0;
  for (const double v : values) largest = std::max(largest, std::abs(v));
  return largest;
}

// The time series passes through every frame: within 5% of the motion's amplitude (linear
// interpolation between 48 rows a period misses a sine by 0.2%; another run's rows miss by
// about the amplitude).
bool throughEveryFrame(const CavityTrace& rows, const Trajectory& t, double tolerance) {
  double amplitude = 0.0;
  for (const TrajectoryFrame& f : t.frames) {
    amplitude = std::max(amplitude, std::abs(f.cavityDisplacement));
  }
  for (const TrajectoryFrame& f : t.frames) {
    const double x = interpolate(rows, f.time, tolerance);
    if (!(std::abs(x - f.cavityDisplacement) <= 0.05 * amplitude + 1e-12)) return false;
  }
  return true;
}

}  // namespace

CavityTrace cavityTrace(const std::string& runDir, const Trajectory& t) {
  const double from = t.frames.front().time, to = t.frames.back().time;
  // The time series keeps nine significant digits.
  const double tolerance = 1e-8 * std::max(1.0, std::abs(to));
  CavityTrace rows;
  const bool finer =
      readRows(std::filesystem::path(runDir) / "timeseries.csv", from, to, tolerance, rows) &&
      rows.time.size() > t.frames.size() && throughEveryFrame(rows, t, tolerance);
  CavityTrace trace;
  if (finer) {
    trace = std::move(rows);
    trace.source = "timeseries.csv";
  } else {
    for (const TrajectoryFrame& f : t.frames) {
      trace.time.push_back(f.time);
      trace.displacement.push_back(f.cavityDisplacement);
    }
    trace.source = "trajectory.json";
  }
  trace.amplitude = std::max(largestMagnitude(trace.displacement), 1e-6);
  trace.period = t.frequency > 0.0 ? 1.0 / t.frequency : 0.0;
  return trace;
}

}  // namespace granudamp

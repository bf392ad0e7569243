#pragma once
// A synthetic report.json for the tests of what reads one (the findings, the reproduction
// page): curves of (x, y) in SI, each with its swept parameters and its points' intervals.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granudamp::testing {

// One curve of a synthetic study, in SI.
struct SyntheticCurve {
  std::string label;
  nlohmann::json parameters;  // e.g. {"particles.mass_ratio": 0.092}
  std::vector<double> x, y;
  int particles = 200;
  double relative = 0.0;  // each point's interval: y (1 +- relative)
};

// A minimal report.json: a point for each curve (its parameters), and the curves.
inline nlohmann::json report(const std::vector<SyntheticCurve>& curves) {
  nlohmann::json r = {{"points", nlohmann::json::array()}, {"curves", nlohmann::json::array()}};
  for (const SyntheticCurve& c : curves) {
    nlohmann::json point = c.parameters;
    point["curve"] = c.label;
    point["direction"] = "up";
    point["particle_count"] = c.particles;
    r["points"].push_back(point);
    std::vector<double> low, high;
    for (const double y : c.y) {
      low.push_back(y * (1.0 - c.relative));
      high.push_back(y * (1.0 + c.relative));
    }
    r["curves"].push_back({{"label", c.label}, {"curve", c.label}, {"direction", "up"},
                           {"x", c.x}, {"y", c.y}, {"y_ci_low", low}, {"y_ci_high", high}});
  }
  return r;
}

// The frequencies (Hz) the synthetic curves of a frequency response run over.
inline const std::vector<double> kFrequencies = {10.0, 11.0, 12.0};

}  // namespace granudamp::testing

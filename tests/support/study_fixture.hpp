#pragma once
// What the study tests share: a small study and reports compared without their timings.
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace granudamp_test {

// A 3-point frequency response of a small bed at preview fidelity, a few seconds in all.
inline std::string smallStudy(const std::string& extra = "") {
  return std::string(R"({
  "kind": "frequency_response",
  "base": ")") + GRANUDAMP_CASES + R"(/table1.json",
  "set": { "particles.count": 30, "time.settle": 0.1 },
  "x": { "key": "excitation.frequency", "values": [10.5, 11.0, 11.5] },
  "steady_state": { "block_periods": 2, "max_time": 1.5 })" +
         extra + "\n}\n";
}

inline nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The points without what depends on the machine's speed.
inline nlohmann::json comparable(nlohmann::json points) {
  for (nlohmann::json& p : points) {
    for (const char* timing : {"wall_seconds", "settle_wall_seconds", "warmup_wall_seconds",
                               "measured_wall_seconds", "particle_steps_per_second"}) {
      p.erase(timing);
    }
  }
  return points;
}

}  // namespace granudamp_test

#pragma once
// What one study point measured, or why it failed: the content of DIR/points/KEY.json, typed.
// JSON only on disk and on the wire between ranks (to_json/from_json); everything else reads
// the fields.
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "steady_state.hpp"

namespace granudamp {

struct PointOutcome {
  std::optional<std::string> error;  // set: the point failed, nothing below is measured
  bool converged = false;            // steady by the study's criterion before max_time
  double rmsDisplacement = 0.0;      // m, the measured window's r.m.s. of X
  double maxDisplacement = 0.0;      // m
  double excitedTime = 0.0;          // s of excitation run
  double settleTime = 0.0;           // s of settling before it
  std::array<double, 2> measurementWindow{};  // s, start and end in excitation time
  std::vector<double> blockRms;      // m, each block's r.m.s., in order
  double powerInput = 0.0;           // W
  double energyBalanceError = 0.0;   // relative
  double maxOverlapRatio = 0.0;      // overlap / radius, worst
  int particlesOutside = 0;
  int particleCount = 0;
  double massRatio = 0.0;
  double timeStep = 0.0;             // s
  long steps = 0;                    // settling and excitation
  double wallSeconds = 0.0;
  double particleStepsPerSecond = 0.0;
  std::string key;                   // this point's cache key
  std::string continuedFrom;         // the key of the point it started from; empty: fresh

  bool failed() const { return error.has_value(); }
};

// A finished steady-state run of a point.
PointOutcome measuredOutcome(const SteadyRun& run, const LoadedCase& loaded);
// A point that could not be run (an unstable simulation, particles that do not fit).
PointOutcome failedOutcome(std::string error);

// A failed point keeps only error, converged, key and continued_from, as it always has.
void to_json(nlohmann::json& j, const PointOutcome& o);
// Throws nlohmann::json::exception when a measured point lacks a field.
void from_json(const nlohmann::json& j, PointOutcome& o);

}  // namespace granudamp

#include "point_outcome.hpp"

namespace granudamp {

using nlohmann::json;

PointOutcome measuredOutcome(const SteadyRun& s, const LoadedCase& loaded) {
  const RunResult& r = s.run;
  PointOutcome o;
  o.rmsDisplacement = r.rmsDisplacement;
  o.maxDisplacement = r.maxDisplacement;
  o.converged = s.converged;
  o.excitedTime = s.excitedTime;
  o.settleTime = static_cast<double>(r.settleSteps) * r.timeStep;
  o.measurementWindow = {r.window.start, r.window.end};
  o.blockRms = s.blockRms;
  o.powerInput = r.powerInput;
  o.energyBalanceError = r.balance.relativeError;
  o.maxOverlapRatio = r.maxOverlapRatio;
  o.particlesOutside = r.particlesOutside;
  o.particleCount = r.particleCount;
  o.massRatio = loaded.derived.massRatio;
  o.timeStep = r.timeStep;
  o.steps = r.settleSteps + r.excitedSteps;
  o.wallSeconds = r.wallSeconds;
  o.particleStepsPerSecond = r.particleStepsPerSecond;
  return o;
}

PointOutcome failedOutcome(std::string error) {
  PointOutcome o;
  o.error = std::move(error);
  return o;
}

void to_json(json& j, const PointOutcome& o) {
  const json continuedFrom = o.continuedFrom.empty() ? json(nullptr) : json(o.continuedFrom);
  if (o.failed()) {
    j = {{"error", *o.error}, {"converged", false}, {"key", o.key},
         {"continued_from", continuedFrom}};
    return;
  }
  j = {
      {"rms_displacement", o.rmsDisplacement},
      {"max_displacement", o.maxDisplacement},
      {"converged", o.converged},
      {"excited_time", o.excitedTime},
      {"settle_time", o.settleTime},
      {"measurement_window", o.measurementWindow},
      {"block_rms", o.blockRms},
      {"power_input", o.powerInput},
      {"energy_balance_error", o.energyBalanceError},
      {"max_overlap_ratio", o.maxOverlapRatio},
      {"particles_outside", o.particlesOutside},
      {"particle_count", o.particleCount},
      {"mass_ratio", o.massRatio},
      {"time_step", o.timeStep},
      {"steps", o.steps},
      {"wall_seconds", o.wallSeconds},
      {"particle_steps_per_second", o.particleStepsPerSecond},
      {"key", o.key},
      {"continued_from", continuedFrom},
  };
}

void from_json(const json& j, PointOutcome& o) {
  o = PointOutcome{};
  o.key = j.at("key").get<std::string>();
  const json& from = j.at("continued_from");
  if (!from.is_null()) o.continuedFrom = from.get<std::string>();
  if (j.contains("error")) {
    o.error = j.at("error").get<std::string>();
    return;
  }
  j.at("rms_displacement").get_to(o.rmsDisplacement);
  j.at("max_displacement").get_to(o.maxDisplacement);
  j.at("converged").get_to(o.converged);
  j.at("excited_time").get_to(o.excitedTime);
  j.at("settle_time").get_to(o.settleTime);
  j.at("measurement_window").get_to(o.measurementWindow);
  j.at("block_rms").get_to(o.blockRms);
  j.at("power_input").get_to(o.powerInput);
  j.at("energy_balance_error").get_to(o.energyBalanceError);
  j.at("max_overlap_ratio").get_to(o.maxOverlapRatio);
  j.at("particles_outside").get_to(o.particlesOutside);
  j.at("particle_count").get_to(o.particleCount);
  j.at("mass_ratio").get_to(o.massRatio);
  j.at("time_step").get_to(o.timeStep);
  j.at("steps").get_to(o.steps);
  j.at("wall_seconds").get_to(o.wallSeconds);
  j.at("particle_steps_per_second").get_to(o.particleStepsPerSecond);
}

}  // namespace granudamp

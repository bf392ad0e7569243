#include "point_outcome.hpp"

#include <cmath>

#include <algorithm>

namespace granudamp {

using nlohmann::json;

PointOutcome measuredOutcome(const SteadyRun& s, const LoadedCase& loaded) {
  const RunResult& r = s.run;
  PointOutcome o;
  o.rms = r.rmsInterval.rms;
  o.rms.value = r.rmsDisplacement;
  o.maxDisplacement = r.maxDisplacement;
  o.converged = s.converged;
  o.excitedTime = s.excitedTime;
  o.settleTime = static_cast<double>(r.settleSteps) * r.timeStep;
  o.measurementWindow = {r.window.start, r.window.end};
  o.blockRms = s.blockRms;
  o.decay = r.decay;
  o.warmupTime = s.warmupTime;
  o.blocksUsed = r.rmsInterval.blocksUsed;
  o.batches = r.rmsInterval.batches;
  o.independentBatches = r.rmsInterval.independentBatches;
  o.warmupEnded = r.rmsInterval.warmupEnded;
  o.bandInterval = r.rmsInterval.band;
  o.rigidStart = s.rigidStart;
  o.powerInput = r.powerInput;
  o.energyBalanceError = r.balance.relativeError;
  o.maxOverlapRatio = r.maxOverlapRatio;
  o.particlesOutside = r.particlesOutside;
  o.particleCount = r.particleCount;
  o.massRatio = loaded.derived.massRatio;
  o.timeStep = r.timeStep;
  o.steps = r.settleSteps + r.excitedSteps;
  o.wallSeconds = r.wallSeconds;
  o.settleWallSeconds = std::max(0.0, r.wallSeconds - r.excitedWallSeconds);
  o.warmupWallSeconds =
      s.excitedTime > 0.0 ? r.excitedWallSeconds * s.warmupTime / s.excitedTime : 0.0;
  o.measuredWallSeconds = std::max(0.0, r.excitedWallSeconds - o.warmupWallSeconds);
  o.particleStepsPerSecond = r.particleStepsPerSecond;
  if (r.bedForce) {
    const Excitation& e = loaded.scene.excitation;
    const double w = 2.0 * M_PI * e.frequency, g = loaded.scene.gravity.norm();
    const BedForceEstimate& f = *r.bedForce;
    o.damper = DamperResponse{e.amplitude,
                              e.frequency,
                              g > 0.0 ? e.amplitude * w * w / g : 0.0,
                              loaded.derived.particleMass * loaded.derived.particleCount,
                              f.effectiveMass,
                              f.effectiveDamping,
                              f.power,
                              f.harmonicShare,
                              f.dissipatedPower,
                              f.forceAmplitude,
                              f.lossFactor};
    o.powerInput = f.power.value;
  }
  return o;
}

namespace {

DamperResponse pooledDamper(const std::vector<PointOutcome>& starts) {
  DamperResponse pooled = *starts.front().damper;
  const auto pool = [&](Interval DamperResponse::*field) {
    std::vector<Interval> each;
    for (const PointOutcome& o : starts) each.push_back((*o.damper).*field);
    return poolStarts(each).interval;
  };
  pooled.effectiveMass = pool(&DamperResponse::effectiveMass);
  pooled.effectiveDamping = pool(&DamperResponse::effectiveDamping);
  pooled.power = pool(&DamperResponse::power);
  pooled.harmonicShare = pool(&DamperResponse::harmonicShare);
  pooled.dissipatedPower = pooled.forceAmplitude = 0.0;
  for (const PointOutcome& o : starts) {
    pooled.dissipatedPower += o.damper->dissipatedPower / static_cast<double>(starts.size());
    pooled.forceAmplitude += o.damper->forceAmplitude / static_cast<double>(starts.size());
  }
  const double w = 2.0 * M_PI * pooled.frequency;
  pooled.lossFactor = pooled.effectiveMass.value != 0.0
                          ? pooled.effectiveDamping.value / (pooled.effectiveMass.value * w)
                          : NAN;
  return pooled;
}

}  // namespace

PointOutcome pooledOutcome(const std::vector<PointOutcome>& starts) {
  if (starts.size() == 1) return starts.front();
  for (const PointOutcome& o : starts) {
    if (o.failed()) return o;
  }
  PointOutcome pooled = starts.front();
  std::vector<Interval> intervals;
  pooled.converged = true;
  pooled.excitedTime = pooled.settleTime = pooled.wallSeconds = 0.0;
  pooled.settleWallSeconds = pooled.warmupWallSeconds = pooled.measuredWallSeconds = 0.0;
  pooled.steps = 0;
  pooled.powerInput = pooled.particleStepsPerSecond = 0.0;
  const double n = static_cast<double>(starts.size());
  for (std::size_t j = 0; j < starts.size(); ++j) {
    const PointOutcome& o = starts[j];
    intervals.push_back(o.rms);
    pooled.startResults.push_back(StartSummary{static_cast<int>(j), o.rms, o.batches,
                                               o.converged, o.excitedTime, o.key});
    pooled.converged = pooled.converged && o.converged;
    pooled.excitedTime += o.excitedTime;
    pooled.settleTime += o.settleTime;
    pooled.wallSeconds += o.wallSeconds;
    pooled.settleWallSeconds += o.settleWallSeconds;
    pooled.warmupWallSeconds += o.warmupWallSeconds;
    pooled.measuredWallSeconds += o.measuredWallSeconds;
    pooled.steps += o.steps;
    pooled.powerInput += o.powerInput / n;
    pooled.particleStepsPerSecond += o.particleStepsPerSecond / n;
    pooled.maxDisplacement = std::max(pooled.maxDisplacement, o.maxDisplacement);
    pooled.warmupTime = std::max(pooled.warmupTime, o.warmupTime);
    pooled.blocksUsed = std::min(pooled.blocksUsed, o.blocksUsed);
    pooled.batches = std::min(pooled.batches, o.batches);
    pooled.independentBatches = pooled.independentBatches && o.independentBatches;
    pooled.warmupEnded = pooled.warmupEnded && o.warmupEnded;
    pooled.bandInterval = pooled.bandInterval || o.bandInterval;
    pooled.energyBalanceError = std::max(pooled.energyBalanceError, o.energyBalanceError);
    pooled.maxOverlapRatio = std::max(pooled.maxOverlapRatio, o.maxOverlapRatio);
    pooled.particlesOutside = std::max(pooled.particlesOutside, o.particlesOutside);
  }
  const PooledStarts p = poolRmsStarts(intervals);
  pooled.rms = p.interval;
  // Starts still in their transient may disagree for that alone: their hull is the
  // interval, but only precise starts that disagree show two states.
  pooled.multistable = p.disagree && pooled.converged;
  pooled.starts = static_cast<int>(starts.size());
  if (pooled.damper) {
    pooled.damper = pooledDamper(starts);
    pooled.powerInput = pooled.damper->power.value;
  }
  return pooled;
}

PointOutcome failedOutcome(std::string error) {
  PointOutcome o;
  o.error = std::move(error);
  return o;
}

void to_json(json& j, const StartSummary& s) {
  j = {{"start", s.start},         {"rms_displacement", s.rms.value}, {"rms_ci_low", s.rms.low},
       {"rms_ci_high", s.rms.high}, {"batches", s.batches},           {"converged", s.converged},
       {"excited_time", s.excitedTime}, {"key", s.key}};
}

void from_json(const json& j, StartSummary& s) {
  j.at("start").get_to(s.start);
  j.at("rms_displacement").get_to(s.rms.value);
  j.at("rms_ci_low").get_to(s.rms.low);
  j.at("rms_ci_high").get_to(s.rms.high);
  j.at("batches").get_to(s.batches);
  s.rms.dof = s.batches >= 2 ? s.batches - 1 : 0;
  j.at("converged").get_to(s.converged);
  j.at("excited_time").get_to(s.excitedTime);
  j.at("key").get_to(s.key);
}

namespace {

// A free decay's analysis as the point file keeps it (the trackers' cycle speeds are left out).
json decayJson(const DecayAnalysis& d) {
  return {{"t", d.peakTime},
          {"amplitude", d.peakAmplitude},
          {"ratio_amplitude", d.ratioAmplitude},
          {"equivalent_damping_ratio", d.equivalentDampingRatio},
          {"damped_frequency", d.dampedFrequency},
          {"stick_amplitude",
           std::isfinite(d.stickAmplitude) ? json(d.stickAmplitude) : json(nullptr)}};
}

DecayAnalysis decayOf(const json& j) {
  DecayAnalysis d;
  j.at("t").get_to(d.peakTime);
  j.at("amplitude").get_to(d.peakAmplitude);
  j.at("ratio_amplitude").get_to(d.ratioAmplitude);
  j.at("equivalent_damping_ratio").get_to(d.equivalentDampingRatio);
  j.at("damped_frequency").get_to(d.dampedFrequency);
  const json& stick = j.at("stick_amplitude");
  d.stickAmplitude = stick.is_null() ? NAN : stick.get<double>();
  return d;
}

// An interval as the point file keeps it: NAME, NAME_ci_low, NAME_ci_high, NAME_ci_dof (the
// dof pools starts read back; the report leaves it out).
void putInterval(json& j, const std::string& name, const Interval& x) {
  j[name] = x.value;
  j[name + "_ci_low"] = x.exists() ? json(x.low) : json(nullptr);
  j[name + "_ci_high"] = x.exists() ? json(x.high) : json(nullptr);
  j[name + "_ci_dof"] = x.dof;
}
Interval getInterval(const json& j, const std::string& name, double confidence) {
  Interval x;
  j.at(name).get_to(x.value);
  j.at(name + "_ci_dof").get_to(x.dof);
  x.confidence = confidence;
  x.low = x.exists() ? j.at(name + "_ci_low").get<double>() : x.value;
  x.high = x.exists() ? j.at(name + "_ci_high").get<double>() : x.value;
  return x;
}

void putDamper(json& j, const DamperResponse& d) {
  j["amplitude"] = d.amplitude;
  j["frequency"] = d.frequency;
  j["acceleration"] = d.acceleration;
  j["bed_mass"] = d.bedMass;
  putInterval(j, "effective_mass", d.effectiveMass);
  putInterval(j, "effective_damping", d.effectiveDamping);
  putInterval(j, "power_input", d.power);
  putInterval(j, "harmonic_share", d.harmonicShare);
  j["effective_mass_ratio"] = d.bedMass > 0.0 ? json(d.effectiveMass.value / d.bedMass) : json(nullptr);
  j["dissipated_power"] = d.dissipatedPower;
  j["force_amplitude"] = d.forceAmplitude;
  j["loss_factor"] = std::isfinite(d.lossFactor) ? json(d.lossFactor) : json(nullptr);
}

DamperResponse damperOf(const json& j, double confidence) {
  DamperResponse d;
  j.at("amplitude").get_to(d.amplitude);
  j.at("frequency").get_to(d.frequency);
  j.at("acceleration").get_to(d.acceleration);
  j.at("bed_mass").get_to(d.bedMass);
  d.effectiveMass = getInterval(j, "effective_mass", confidence);
  d.effectiveDamping = getInterval(j, "effective_damping", confidence);
  d.power = getInterval(j, "power_input", confidence);
  d.harmonicShare = getInterval(j, "harmonic_share", confidence);
  j.at("dissipated_power").get_to(d.dissipatedPower);
  j.at("force_amplitude").get_to(d.forceAmplitude);
  const json& loss = j.at("loss_factor");
  d.lossFactor = loss.is_null() ? NAN : loss.get<double>();
  return d;
}

}  // namespace

void to_json(json& j, const PointOutcome& o) {
  const json continuedFrom = o.continuedFrom.empty() ? json(nullptr) : json(o.continuedFrom);
  if (o.failed()) {
    j = {{"error", *o.error}, {"converged", false}, {"key", o.key},
         {"continued_from", continuedFrom}};
    return;
  }
  j = {
      {"rms_displacement", o.rms.value},
      {"rms_ci_low", o.rms.low},
      {"rms_ci_high", o.rms.high},
      {"rms_ci_rel", o.rms.relativeHalfWidth()},
      {"rms_ci_confidence", o.rms.confidence},
      {"rms_ci_dof", o.rms.dof},
      {"warmup_time", o.warmupTime},
      {"blocks_used", o.blocksUsed},
      {"batches", o.batches},
      {"independent_batches", o.independentBatches},
      {"warmup_ended", o.warmupEnded},
      {"band_interval", o.bandInterval},
      {"rigid_start", o.rigidStart},
      {"starts", o.starts},
      {"multistable", o.multistable},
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
      {"settle_wall_seconds", o.settleWallSeconds},
      {"warmup_wall_seconds", o.warmupWallSeconds},
      {"measured_wall_seconds", o.measuredWallSeconds},
      {"particle_steps_per_second", o.particleStepsPerSecond},
      {"key", o.key},
      {"continued_from", continuedFrom},
  };
  if (!o.startResults.empty()) j["start_results"] = o.startResults;
  if (o.decay) j["decay"] = decayJson(*o.decay);
  if (o.damper) putDamper(j, *o.damper);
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
  j.at("rms_displacement").get_to(o.rms.value);
  j.at("rms_ci_low").get_to(o.rms.low);
  j.at("rms_ci_high").get_to(o.rms.high);
  j.at("rms_ci_confidence").get_to(o.rms.confidence);
  j.at("rms_ci_dof").get_to(o.rms.dof);
  j.at("warmup_time").get_to(o.warmupTime);
  j.at("blocks_used").get_to(o.blocksUsed);
  j.at("batches").get_to(o.batches);
  j.at("independent_batches").get_to(o.independentBatches);
  j.at("warmup_ended").get_to(o.warmupEnded);
  j.at("band_interval").get_to(o.bandInterval);
  j.at("rigid_start").get_to(o.rigidStart);
  j.at("starts").get_to(o.starts);
  j.at("multistable").get_to(o.multistable);
  if (j.contains("start_results")) j.at("start_results").get_to(o.startResults);
  for (StartSummary& start : o.startResults) start.rms.confidence = o.rms.confidence;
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
  j.at("settle_wall_seconds").get_to(o.settleWallSeconds);
  j.at("warmup_wall_seconds").get_to(o.warmupWallSeconds);
  j.at("measured_wall_seconds").get_to(o.measuredWallSeconds);
  j.at("particle_steps_per_second").get_to(o.particleStepsPerSecond);
  if (j.contains("decay")) o.decay = decayOf(j.at("decay"));
  if (j.contains("effective_mass")) o.damper = damperOf(j, o.rms.confidence);
}

}  // namespace granudamp

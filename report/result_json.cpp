#include "result_json.hpp"

#include <sstream>

#include "cavity_walls.hpp"
#include "drive_report.hpp"
#include "run_warnings.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

RunFacts runFacts(const RunResult& r) {
  RunFacts f;
  f.maxOverlapRatio = r.maxOverlapRatio;
  f.energyBalanceError = r.balance.relativeError;
  f.particlesOutside = r.particlesOutside;
  return f;  // a fixed run has no precision to reach
}

json energyStateToJson(const EnergyState& e) {
  return json{{"translational", e.translational},
              {"rotational", e.rotational},
              {"gravity", e.gravity},
              {"normal_elastic", e.normalElastic},
              {"tangential_elastic", e.tangentialElastic},
              {"primary_kinetic", e.primaryKinetic},
              {"primary_spring", e.primarySpring},
              {"total", e.total()}};
}

// The walls a run touched, by the names of docs/case_reference.md's frame.
json wallsTouched(unsigned bits) {
  json names = json::array();
  for (int w = 0; w < 6; ++w) {
    if (bits & (1u << w)) names.push_back(kCavityWalls[w].plane);
  }
  return names;
}

// One number of the r.m.s. interval, or null where the window has too few periods for one.
json intervalEnd(const Interval& e, double value) {
  return e.exists() ? json(value) : json(nullptr);
}

json activeTermsJson(const ActiveTerms& a) {
  return json{{"particle_contacts", a.particleContacts},
              {"wall_contacts", a.wallContacts},
              {"normal_damping", a.normalDamping},
              {"friction", a.friction},
              {"rotation", a.rotation},
              {"gravity", a.gravity},
              {"primary_system", a.primary},
              {"walls_touched", wallsTouched(a.wallsTouched)}};
}

// The energy balance, the ledger's terms and the energies at the start and the end.
json energyJson(const RunResult& r) {
  return json{{"work_in", r.balance.workIn},
              {"stored_change", r.balance.storedChange},
              {"dissipated", r.balance.dissipated},
              {"residual", r.balance.residual},
              {"support_work", r.ledger.supportWork},
              {"force_work", r.ledger.forceWork},
              {"wall_work", r.ledger.wallWork},
              {"normal_damping", r.ledger.normalDamping},
              {"friction", r.ledger.friction},
              {"primary_damping", r.ledger.primaryDamping},
              {"initial", energyStateToJson(r.initialEnergy)},
              {"final", energyStateToJson(r.finalEnergy)}};
}

json stageSecondsJson(const StageTimes& t) {
  return json{{"cavity", t.cavity},
              {"advance", t.advance},
              {"neighbor", t.neighbor},
              {"pair_contacts", t.pairContacts},
              {"wall_contacts", t.wallContacts},
              {"primary", t.primary},
              {"checks", t.checks},
              {"finish", t.finish}};
}

}  // namespace

json runResultToJson(const RunResult& r, const LoadedCase& loaded) {
  std::ostringstream hash;
  hash << std::hex << r.stateHash;
  json out{
      {"granudamp_version", GRANUDAMP_VERSION},
      {"case_file", loaded.source},
      {"case", loaded.resolved},
      {"derived", derivedToJson(loaded.derived)},
      {"rms_displacement", r.rmsDisplacement},
      {"max_displacement", r.maxDisplacement},
      {"measurement_window", {r.window.start, r.window.end}},
      {"measurement_periods", r.window.periods},
      // The window's periods are the blocks of the interval; the user chose the window, so
      // no warm-up is deleted from it, and a run is one start.
      {"rms_ci_low", intervalEnd(r.rmsInterval.rms, r.rmsInterval.rms.low)},
      {"rms_ci_high", intervalEnd(r.rmsInterval.rms, r.rmsInterval.rms.high)},
      {"rms_ci_rel", intervalEnd(r.rmsInterval.rms, r.rmsInterval.rms.relativeHalfWidth())},
      {"interval_batches", r.rmsInterval.batches},
      {"independent_batches", r.rmsInterval.independentBatches},
      {"warmup_time", 0.0},
      {"starts", 1},
      {"multistable", false},
      {"excited_time", static_cast<double>(r.excitedSteps) * r.timeStep},
      {"power_input", r.powerInput},
      {"energy_balance_error", r.balance.relativeError},
      {"particle_count", r.particleCount},
      {"steps", r.settleSteps + r.excitedSteps},
      {"settle_steps", r.settleSteps},
      {"excited_steps", r.excitedSteps},
      {"time_step", r.timeStep},
      {"wall_seconds", r.wallSeconds},
      {"excited_wall_seconds", r.excitedWallSeconds},
      {"particle_steps_per_second", r.particleStepsPerSecond},
      {"threads", r.threads},
      {"contact_kernel", r.contactKernel},
      {"max_overlap_ratio", r.maxOverlapRatio},
      {"particles_outside", r.particlesOutside},
      {"warnings", warningsJson(runWarnings(loaded, runFacts(r)))},
      {"neighbor_rebuilds", r.neighborRebuilds},
      {"state_hash", hash.str()},
      {"active_terms", activeTermsJson(r.active)},
      {"energy", energyJson(r)},
      {"stage_seconds", stageSecondsJson(r.stageTimes)},
  };
  if (r.decay) out["decay"] = decayJson(r, loaded);
  if (const json random = randomJson(r, loaded); !random.is_null()) out["random"] = random;
  return out;
}

}  // namespace granudamp

#pragma once
// Every key of a study file, and the fidelity presets that give a study its defaults: the
// study's counterpart of case_schema, checked by the same Validator. What the keys mean:
// docs/studies.md.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "schema.hpp"
#include "steady_state.hpp"
#include "validator.hpp"

namespace granudamp {

const Schema& studySchema();

// One key under steady_state: its name there, the setting it fills, its schema entry. The list
// is the one description of the criterion's keys: the schema, the study reader and writer and
// a point's cache key all walk it.
struct SteadyStateKey {
  const char* name;
  std::variant<int SteadyStateSettings::*, double SteadyStateSettings::*,
               bool SteadyStateSettings::*>
      field;
  KeySpec spec;
};
const std::vector<SteadyStateKey>& steadyStateKeys();
// Stores a value the schema has checked.
void setSteadyStateValue(SteadyStateSettings& s, const SteadyStateKey& key,
                         const nlohmann::json& value);
// Every key's value by name: the resolved study's steady_state, a point's cache key.
nlohmann::json steadyStateJson(const SteadyStateSettings& s);

// A fidelity preset fixes the case's time keys and the steady-state criterion; the study
// file and --set override any of them. Values and their reasons: docs/studies.md.
struct FidelityPreset {
  const char* name;
  nlohmann::json caseSettings;  // dotted case path -> value
  SteadyStateSettings steadyState;
  double frequencyTolerance;  // Hz
  // The ledger's relative error a point may show before it warns (energy_balance), where the
  // preset's step is knowingly coarser than the run's default limit assumes; none: the run's.
  std::optional<double> energyBalanceLimit;
  // The fewest steps a contact a point may take before it warns (steps_per_contact): the
  // preset's own step rule where it is coarser than the run's; none: the run's.
  std::optional<double> leastStepsPerContact;
};

const std::vector<FidelityPreset>& fidelityPresets();  // the first is the default
const FidelityPreset* findPreset(const std::string& name);

// The members of a curve {label, set}, for did-you-mean hints.
const Schema& curveSchema();

// A study's list of values: [v, ...], or a range {from, to, step} / {from, to, count}; `at`
// is its JSON pointer ("/x", "/grid/particles.radius"). Empty after reporting a problem.
std::vector<nlohmann::json> readValueList(const nlohmann::json& list, const std::string& at,
                                          bool numeric, Validator& v);
// The values as numbers, each above the one before; empty after reporting otherwise.
std::vector<double> increasingValues(const std::vector<nlohmann::json>& values,
                                     const std::string& at, Validator& v);

}  // namespace granudamp

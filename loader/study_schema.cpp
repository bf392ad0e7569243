#include "study_schema.hpp"

#include <cmath>
#include <optional>
#include <variant>

namespace granudamp {

namespace {

// "must be "a", "b" or "c"": a choice key's rule, as study files have always said it.
KeySpec withChoiceRule(KeySpec k) {
  std::string list;
  for (std::size_t i = 0; i < k.choices.size(); ++i) {
    list += (i == 0                      ? ""
             : i + 1 == k.choices.size() ? " or "
                                         : ", ") +
            ("\"" + k.choices[i] + "\"");
  }
  return withRule(std::move(k), "must be " + list);
}

Schema buildStudySchema() {
  std::vector<std::string> fidelities;
  for (const FidelityPreset& p : fidelityPresets()) fidelities.emplace_back(p.name);
  // A version of 1.0 passes, as it always has: not a literal integer.
  KeySpec version =
      withRule(integerKey("schema_version", 1, "study file format version", 1, 1), "must be 1");
  std::vector<KeySpec> keys = {
      version,
      withChoiceRule(choiceKey("kind", nullptr, {"frequency_response", "peak_over_frequency", "sweep",
                                                "characterization"},
                               "r.m.s. of x against f per curve, the peak over f against "
                               "a swept key, r.m.s. of x against any case key, or a damper's "
                               "effective mass and damping against f (required)")),
      withRule(KeySpec{"title", KeyType::String, "", "", "shown on the report and plots"},
               "must be a string"),
      structured("base", "", "the base case: a case file (relative to the study) or inline"),
      structured("set", "", "case keys by dotted path, set on the base after the preset"),
      withChoiceRule(choiceKey("fidelity", fidelities.front(), fidelities,
                               "preset of the time keys and the steady-state criterion")),
      structured("x", "", "{key, values} or {key, from, to, step or count}: the swept case key"),
      structured("frequency", "Hz",
                 "peak studies: {from, to, step or count, tolerance} of the peak search"),
      structured("curves", "", "[{label, set}]: named variants of the base case"),
      structured("grid", "", "{case key: values}: a curve for every combination"),
      structured("accelerations", "",
                 "characterization: levels Gamma = a w^2 / g, one curve each"),
      KeySpec{"continuation.enabled", KeyType::Boolean, true, "",
              "each point starts from the state of the point before it"},
      withChoiceRule(choiceKey("continuation.direction", "up", {"up", "down", "both"},
                               "direction of the sweep along x (both: two curves)")),
      KeySpec{"peak.refine", KeyType::Boolean, true, "",
              "frequency responses: each curve's maximum refined by golden sections around "
              "its grid maximum (the peak studies' search)"},
      optionalNumberKey("peak.tolerance", "Hz",
                        "frequency responses: the refinement stops when the bracket is this "
                        "narrow (default: a fifth of the grid's spacing, at least the fidelity's peak "
                        "tolerance)",
                        1e-4, false),
  };
  std::string steadyStateNames;
  for (const SteadyStateKey& k : steadyStateKeys()) {
    keys.push_back(k.spec);
    steadyStateNames += (steadyStateNames.empty() ? "" : ", ") + std::string(k.name);
  }
  std::vector<SchemaSection> sections = {
      {"",
       "a study has schema_version, kind, title, base, set, fidelity, x, frequency, curves, "
       "grid, accelerations, continuation, peak, steady_state",
       "must be an object"},
      {"continuation", "continuation has enabled and direction", "must be {enabled, direction}"},
      {"peak", "peak has refine and tolerance", "must be {refine, tolerance}"},
      {"steady_state", "steady_state has " + steadyStateNames, "must be an object"},
  };
  return Schema(std::move(keys), std::move(sections), "");
}

// The members of a range, for did-you-mean hints.
const Schema& rangeSchema() {
  static const Schema schema(
      {structured("from", "", "first value"), structured("to", "", "last value (included)"),
       structured("step", "", "spacing"), structured("count", "", "number of values")},
      {{"", "a range has from, to and step or count", "must be an object"}}, "");
  return schema;
}

std::vector<nlohmann::json> readListed(const nlohmann::json& list, const std::string& at,
                                       bool numeric, Validator& v) {
  std::vector<nlohmann::json> out;
  if (list.empty()) v.failAt(at, "needs at least one value");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = at + "/" + std::to_string(i);
    if (numeric && !list[i].is_number()) {
      v.failAt(item, "must be a number", list[i]);
      return {};
    }
    if (!list[i].is_primitive() || list[i].is_null()) {
      v.failAt(item, "must be a number, string or boolean", list[i]);
      return {};
    }
    out.push_back(list[i]);
  }
  return out;
}

// {from, to, count}: evenly spaced, both ends included.
std::vector<nlohmann::json> readCounted(const nlohmann::json& range, double from, double to,
                                        const std::string& at, Validator& v) {
  const nlohmann::json& count = range["count"];
  if (!count.is_number_integer() || count.get<long>() < 1 || count.get<long>() > 10000) {
    v.failAt(at + "/count", "must be an integer from 1 to 10000", count);
    return {};
  }
  const long n = count.get<long>();
  if (n == 1 && to != from) v.failAt(at + "/count", "one value needs from = to");
  std::vector<nlohmann::json> out;
  for (long i = 0; i < n; ++i) {
    out.push_back(
        n == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(n - 1));
  }
  return out;
}

// {from, to, step}: from + i step (not accumulated), `to` included when it lies on the grid.
std::vector<nlohmann::json> readStepped(const nlohmann::json& range, double from, double to,
                                        double step, const std::string& at, Validator& v) {
  if (step <= 0.0) {
    v.failAt(at + "/step", "must be positive", range["step"]);
    return {};
  }
  const double span = (to - from) / step;
  if (span > 10000.0) {
    v.failAt(at, "more than 10000 values");
    return {};
  }
  const long n = static_cast<long>(std::floor(span + 1e-9)) + 1;
  std::vector<nlohmann::json> out;
  for (long i = 0; i < n; ++i) out.push_back(from + static_cast<double>(i) * step);
  return out;
}

std::vector<nlohmann::json> readRange(const nlohmann::json& range, const std::string& at,
                                      Validator& v) {
  for (const auto& [key, value] : range.items()) {
    if (!rangeSchema().find(key)) {
      v.failAt(at + "/" + key, "unknown key; " + rangeSchema().unknownKeyHint(key, ""));
    }
  }
  const auto number = [&](const char* key) -> std::optional<double> {
    if (!range.contains(key)) return std::nullopt;
    if (!range[key].is_number()) {
      v.failAt(at + "/" + key, "must be a number", range[key]);
      return std::nullopt;
    }
    return range[key].get<double>();
  };
  const auto from = number("from"), to = number("to"), step = number("step");
  if (!range.contains("from") || !range.contains("to")) {
    v.failAt(at, "a range needs from and to");
    return {};
  }
  if (!from || !to) return {};
  if (range.contains("step") == range.contains("count")) {
    v.failAt(at, "a range needs exactly one of step and count");
    return {};
  }
  if (*to < *from) {
    v.failAt(at, "empty range: to (" + formatValue(*to) + ") is below from (" + formatValue(*from) +
                     ")");
    return {};
  }
  if (range.contains("count")) return readCounted(range, *from, *to, at, v);
  if (!step) return {};
  return readStepped(range, *from, *to, *step, at, v);
}

}  // namespace

// The criterion's keys, in the order the docs list them.
const std::vector<SteadyStateKey>& steadyStateKeys() {
  static const std::vector<SteadyStateKey> keys = {
      {"block_periods", &SteadyStateSettings::blockPeriods,
        literalInteger("steady_state.block_periods",
                       "excitation periods per block, the unit of the analysed series (default: "
                       "the preset's)",
                       1, 1000, "must be an integer from 1 to 1000")},
      {"blocks", &SteadyStateSettings::blocks,
        literalInteger("steady_state.blocks",
                       "blocks kept after the warm-up before a point may stop (default: the "
                       "preset's)",
                       10, 100000, "must be an integer from 10 to 100000")},
      {"precision", &SteadyStateSettings::precision,
        withRule(withMax(optionalNumberKey("steady_state.precision", "-",
                                           "relative half-width of the r.m.s.'s interval a "
                                           "point stops at (default: the preset's)",
                                           0.0, true),
                         0.5, false),
                 "must be a number above 0 and at most 0.5")},
      {"confidence", &SteadyStateSettings::confidence,
        withRule(withMax(optionalNumberKey("steady_state.confidence", "-",
                                           "confidence level of every interval (default 0.95)",
                                           0.5, true),
                         1.0, true),
                 "must be a number above 0.5 and below 1")},
      {"starts", &SteadyStateSettings::starts,
        literalInteger("steady_state.starts",
                       "independent starts pooled at each point (default: the preset's)", 1, 64,
                       "must be an integer from 1 to 64")},
      {"rigid_start", &SteadyStateSettings::rigidStart,
        KeySpec{"steady_state.rigid_start", KeyType::Boolean, true, "",
                "start far from resonance on the rigid system's steady state (primary plus "
                "bed mass) instead of at rest"}},
      {"resonance_time", &SteadyStateSettings::resonanceTime,
        withRule(optionalNumberKey("steady_state.resonance_time", "s",
                                   "excited time a start runs at least where it cannot start on "
                                   "the rigid system's steady state (near resonance; default: "
                                   "the preset's)",
                                   0.0, false),
                 "must be a number >= 0 (s)")},
      {"max_time", &SteadyStateSettings::maxTime,
        withRule(optionalNumberKey("steady_state.max_time", "s",
                                   "excited time after which a point stops with the interval "
                                   "it reached (default: the preset's)",
                                   0.0, true),
                 "must be a positive number (s)")},
  };
  return keys;
}

void setSteadyStateValue(SteadyStateSettings& s, const SteadyStateKey& key,
                         const nlohmann::json& value) {
  std::visit([&](auto member) { value.get_to(s.*member); }, key.field);
}

nlohmann::json steadyStateJson(const SteadyStateSettings& s) {
  nlohmann::json out = nlohmann::json::object();
  for (const SteadyStateKey& k : steadyStateKeys()) {
    out[k.name] = std::visit([&](auto member) { return nlohmann::json(s.*member); }, k.field);
  }
  return out;
}

const Schema& curveSchema() {
  static const Schema schema(
      {KeySpec{"label", KeyType::String, nullptr, "", "the curve's name in plots and tables"},
       structured("set", "", "case keys by dotted path that make this curve")},
      {{"", "a curve has label and set", "must be an object"}}, "");
  return schema;
}

std::vector<nlohmann::json> readValueList(const nlohmann::json& list, const std::string& at,
                                          bool numeric, Validator& v) {
  if (list.is_array()) return readListed(list, at, numeric, v);
  if (!list.is_object()) {
    v.failAt(at, "must be a list of values or a range {from, to, step or count}", list);
    return {};
  }
  return readRange(list, at, v);
}

std::vector<double> increasingValues(const std::vector<nlohmann::json>& values,
                                     const std::string& at, Validator& v) {
  std::vector<double> out;
  for (const nlohmann::json& value : values) out.push_back(value.get<double>());
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (!(out[i] > out[i - 1])) {
      v.failAt(at, "values must increase");
      return {};
    }
  }
  return out;
}

const Schema& studySchema() {
  static const Schema schema = buildStudySchema();
  return schema;
}

const std::vector<FidelityPreset>& fidelityPresets() {
  static const std::vector<FidelityPreset> table = {
      // The cheapest step within 3% of `paper` on the response ladder (docs/benchmarks.md):
      // 8 steps a contact at the scene's own stiffness (3x softer contacts cost the same).
      {"preview",
       {{"time.step", "auto"}, {"time.steps_per_contact", 8}, {"time.settle", 0.2}},
       // The criterion: measured on fig5a and fig7 (docs/studies.md).
       {.blockPeriods = 1,
        .blocks = 10,
        .precision = 0.05,
        .confidence = kConfidence,
        .starts = 2,
        .maxTime = 30.0,
        .resonanceTime = 10.0},
       0.2,
       // 8 steps a contact close the ledger to 0.1-1% (the paper's figures at preview: the
       // worst 0.8%): within the 3% the response ladder allows this step, so the warnings
       // speak only past what the preset chose: above 1%, or contacts shorter than its 8
       // steps (faster impacts than time.impact_speed assumed).
       1e-2, 8.0},
      {"paper",
       {{"time.step", "auto"}, {"time.steps_per_contact", 50}, {"time.settle", 0.5}},
       {.blockPeriods = 1,
        .blocks = 20,
        .precision = 0.01,
        .confidence = kConfidence,
        .starts = 2,
        .maxTime = 30.0,
        .resonanceTime = 10.0},
       0.02,
       std::nullopt, std::nullopt},
  };
  return table;
}

const FidelityPreset* findPreset(const std::string& name) {
  for (const FidelityPreset& p : fidelityPresets()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

}  // namespace granudamp

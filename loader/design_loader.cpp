#include "design_loader.hpp"

#include <algorithm>
#include <filesystem>

#include "case_document.hpp"
#include "design_schema.hpp"
#include "validator.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

bool positiveNumber(const json& v) { return v.is_number() && v.get<double>() > 0.0; }

// {levels: [...]}: numbers > 0, or a material's names (its levels are their indices).
bool readLevels(const std::string& at, const json& levels, DesignAxis& axis,
                std::vector<std::string>& labels, Validator& v) {
  if (!levels.is_array() || levels.empty()) {
    v.failAt(at + "/levels", "must be a non-empty list", levels);
    return false;
  }
  axis.categorical = axis.key == "particles.material";
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const std::string item = at + "/levels/" + std::to_string(k);
    if (axis.categorical) {
      if (!levels[k].is_string()) {
        v.failAt(item, "must be a material's name");
        continue;
      }
      labels.push_back(levels[k].get<std::string>());
      axis.levels.push_back(static_cast<double>(k));
    } else if (!positiveNumber(levels[k])) {
      v.failAt(item, "must be a number > 0", levels[k]);
    } else {
      axis.levels.push_back(levels[k].get<double>());
    }
  }
  return true;
}

// {from, to}: numbers > 0, from below to.
bool readRange(const std::string& at, const json& entry, DesignAxis& axis, Validator& v) {
  if (axis.key == "particles.material") {
    v.failAt(at, "a material is chosen from {levels: [names]}");
    return false;
  }
  if (!entry.contains("from") || !entry.contains("to")) {
    v.failAt(at, "needs from and to (or levels)");
    return false;
  }
  if (!positiveNumber(entry["from"]) || !positiveNumber(entry["to"])) {
    v.failAt(at, "from and to must be numbers > 0");
    return false;
  }
  axis.low = entry["from"].get<double>();
  axis.high = entry["to"].get<double>();
  if (!(axis.low < axis.high)) {
    v.failAt(at, "empty range: from must be below to (fix a variable with --set " + axis.key +
                     "=VALUE)");
    return false;
  }
  return true;
}

// One design variable from its entry: {from, to} or {levels: [...]}.
void readAxis(const std::string& key, const json& entry, DesignPlan& plan, Validator& v) {
  const std::string at = "/variables/" + key;
  if (!designVariableSchema().find(key)) {
    v.failAt(at, "not a design variable; " + unknownVariableHint(key));
    return;
  }
  if (!entry.is_object()) {
    v.failAt(at, designRangeSchema().objectRule(""), entry);
    return;
  }
  for (const auto& [k, value] : entry.items()) {
    if (!designRangeSchema().find(k)) {
      v.failAt(at + "/" + k, "unknown key; " + designRangeSchema().unknownKeyHint(k, ""));
    }
  }
  DesignAxis axis;
  axis.key = key;
  std::vector<std::string> labels;
  const bool read = entry.contains("levels") ? readLevels(at, entry["levels"], axis, labels, v)
                                             : readRange(at, entry, axis, v);
  if (!read) return;
  plan.axes.push_back(axis);
  plan.labels.push_back(labels);
}

// --set: a design variable is fixed, the design's own keys edit the document, anything else
// goes to each design's study. The variables left to search.
json routeOverrides(json& document, const std::vector<std::string>& overrides, DesignPlan& plan) {
  json variables = document.value("variables", json::object());
  for (const std::string& o : overrides) {
    const auto [key, value] = parseAssignment(o, plan.source + ": --set " + o + ": ");
    const std::string head = key.substr(0, key.find('.'));
    if (designSchema().isSection(head)) {
      *locateKey(document, key, true) = value;
    } else if (variables.is_object() && variables.contains(key)) {
      plan.fixed[key] = value;
      variables.erase(key);
    } else {
      plan.studyOverrides.push_back(o);
    }
  }
  return variables;
}

void readVariables(const json& variables, DesignPlan& plan, Validator& v) {
  if (!variables.is_object() || (variables.empty() && plan.fixed.empty())) {
    v.fail("variables", "must name at least one design variable: {case key: {from, to}}");
    return;
  }
  for (const auto& [key, entry] : variables.items()) readAxis(key, entry, plan, v);
  if (variables.empty()) v.fail("variables", "every variable is fixed by --set: nothing to search");
  if (variables.contains("particles.count") && variables.contains("particles.mass_ratio")) {
    v.fail("variables", "particles.count and particles.mass_ratio are alternatives: vary one");
  }
  if (!plan.axes.empty() && std::all_of(plan.axes.begin(), plan.axes.end(),
                                        [](const DesignAxis& a) { return a.categorical; })) {
    v.fail("variables", "needs a numeric variable besides the material");
  }
}

// The constraint narrows the mass ratio's range (or drops its levels above it).
void applyMaxMassRatio(double maxMassRatio, DesignPlan& plan, Validator& v) {
  const std::string at = "constraints.max_mass_ratio";
  for (DesignAxis& a : plan.axes) {
    if (a.key != "particles.mass_ratio") continue;
    if (a.discrete()) {
      std::erase_if(a.levels, [&](double level) { return level > maxMassRatio; });
      if (a.levels.empty()) {
        v.fail(at, "no level of particles.mass_ratio is within it: nobody can meet it");
      }
    } else if (a.low > maxMassRatio) {
      v.fail(at, "below the smallest particles.mass_ratio (" + json(a.low).dump() +
                     "): nobody can meet it");
    } else {
      a.high = std::min(a.high, maxMassRatio);
    }
  }
  const json* fixed = plan.fixed.contains("particles.mass_ratio")
                          ? &plan.fixed["particles.mass_ratio"]
                          : nullptr;
  if (fixed && fixed->is_number() && fixed->get<double>() > maxMassRatio) {
    v.fail(at, "the fixed particles.mass_ratio exceeds it");
  }
}

// Each member of a section of the design's own keys that passes its rule, in file order.
template <typename Read>
void readSection(const json& document, const char* section, Validator& v, Read read) {
  if (!document.contains(section) || !v.checkIsObject(section, document[section])) return;
  for (const auto& [key, value] : document[section].items()) {
    if (v.checkMember(section, key, value)) read(key, value);
  }
}

void readBudget(const json& document, DesignPlan& plan, Validator& v) {
  const json budget = document.value("budget", json::object());
  if (budget.is_object() && !budget.contains("points") && !budget.contains("core_seconds")) {
    v.fail("budget", "needs points (simulated points over the whole search) or core_seconds");
  }
  readSection(document, "budget", v, [&](const std::string& key, const json& value) {
    if (key == "points") {
      plan.budgetPoints = value.get<int>();
    } else {
      plan.budgetCoreSeconds = value.get<double>();
    }
  });
}

void readSearch(const json& document, DesignPlan& plan, Validator& v) {
  readSection(document, "search", v, [&](const std::string& key, const json& value) {
    if (key == "initial_designs") {
      plan.search.initialDesigns = value.get<int>();
    } else {
      plan.search.stopFraction = value.get<double>();
    }
  });
  plan.search.budget = 1 << 20;  // the points budget stops the search
}

// schema_version, title (the file's name by default) and objective.
void readHeader(const json& document, DesignPlan& plan, Validator& v) {
  const auto valid = [&](const char* key) {
    return document.contains(key) && v.checkMember("", key, document[key]);
  };
  (void)valid("schema_version");  // only checked: version 1 is the only one
  plan.title = valid("title") ? document["title"].get<std::string>()
                              : fs::path(plan.source).stem().string();
  if (valid("objective") && document["objective"] == "band_rms") {
    plan.objective = DesignObjective::BandRms;
  }
}

}  // namespace

bool isDesignDocument(const json& document) {
  return document.is_object() && document.value("kind", json()) == "design";
}

DesignPlan readDesignFile(const std::string& path, const std::vector<std::string>& overrides) {
  json document = readJsonFile(path);
  if (!isDesignDocument(document)) {
    throw CaseError({path + ": /kind: a design file has kind \"design\""});
  }
  DesignPlan plan;
  plan.source = path;
  plan.directory = fs::path(path).parent_path().string();
  Validator v(designSchema(), path);
  v.checkKeysKnown(document, "");
  const json variables = routeOverrides(document, overrides, plan);
  readHeader(document, plan, v);
  readVariables(variables, plan, v);
  readSection(document, "constraints", v, [&](const std::string&, const json& value) {
    applyMaxMassRatio(value.get<double>(), plan, v);
  });
  readBudget(document, plan, v);
  readSearch(document, plan, v);
  v.throwIfFailed();
  // Passed to the study of each design as they are.
  for (const char* k : {"base", "set", "frequency", "fidelity", "steady_state", "continuation"}) {
    if (document.contains(k)) plan.studyTemplate[k] = document[k];
  }
  plan.resolved = document;
  return plan;
}

}  // namespace granudamp

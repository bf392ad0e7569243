#include "study_curves.hpp"

#include <algorithm>
#include <set>

#include "case_loader.hpp"
#include "case_reader.hpp"
#include "case_schema.hpp"
#include "study_schema.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

// The symbols the paper uses in its legends, for labels of grid curves.
std::string gridLabel(const std::string& key, const json& value) {
  struct Symbol {
    const char* key;
    const char* symbol;
    double scale;
    const char* unit;
  };
  static const Symbol symbols[] = {
      {"particles.mass_ratio", "lambda", 1.0, ""}, {"particles.radius", "r", 1e3, " mm"},
      {"cavity.length", "L", 1e3, " mm"},          {"cavity.height", "H", 1e3, " mm"},
      {"cavity.width", "W", 1e3, " mm"},           {"excitation.amplitude", "a", 1e3, " mm"},
      {"particles.count", "N", 1.0, ""},           {"particles.material", "material", 1.0, ""},
  };
  for (const Symbol& s : symbols) {
    if (key != s.key) continue;
    if (!value.is_number()) return std::string(s.symbol) + " = " + value.dump();
    return std::string(s.symbol) + " = " + formatValue(value.get<double>() * s.scale) + s.unit;
  }
  return key + " = " + (value.is_string() ? value.get<std::string>() : value.dump());
}

// One family for a key, its alternative (count and mass_ratio, alpha and restitution) and a
// material's members.
std::string keyFamily(const std::string& key) {
  if (const char* other = alternativeKey(key)) return std::min(key, std::string(other));
  for (const char* m : {"cavity.material", "particles.material"}) {
    if (key.rfind(m, 0) == 0) return m;
  }
  return key;
}

}  // namespace

const json* memberOf(const json& object, const char* key) {
  return object.is_object() && object.contains(key) ? &object.at(key) : nullptr;
}

json caseSettings(const json& settings, const std::string& at, Validator& v) {
  if (!settings.is_object()) {
    v.failAt(at, "must be an object of case keys by dotted path", settings);
    return json::object();
  }
  json probe = json::object();
  for (const auto& [key, value] : settings.items()) {
    try {
      setCaseValue(probe, key, value, v.source() + ": " + at + ": ");
    } catch (const CaseError& e) {
      v.add(e.problems());
    }
  }
  return settings;
}

void checkCaseKey(const json& key, const std::string& at, Validator& v) {
  if (!key.is_string()) {
    v.failAt(at, "must name a case key by its dotted path", key);
  } else if (!findKey(key.get<std::string>())) {
    v.failAt(at, "not a case key", key);
  }
}

void readCurves(const json& document, StudyPlan& plan, Validator& v) {
  const json* curves = memberOf(document, "curves");
  if (!curves) return;
  if (!curves->is_array()) v.fail("curves", "must be a list of {label, set}", *curves);
  for (std::size_t i = 0; curves->is_array() && i < curves->size(); ++i) {
    const json& c = (*curves)[i];
    const std::string at = "curves." + std::to_string(i);
    if (!c.is_object() || !memberOf(c, "label") || !c["label"].is_string()) {
      v.fail(at, "must be {label: string, set: {case keys}}", c);
      continue;
    }
    for (const auto& [key, value] : c.items()) {
      if (!curveSchema().find(key)) {
        v.fail(at + "." + key, "unknown key; " + curveSchema().unknownKeyHint(key, ""));
      }
    }
    plan.curves.push_back(StudyCurve{
        c["label"],
        c.contains("set") ? caseSettings(c["set"], jsonPointer(at + ".set"), v) : json::object()});
  }
}

void readGrid(const json& document, StudyPlan& plan, Validator& v) {
  const json* grid = memberOf(document, "grid");
  if (!grid) return;
  if (!grid->is_object() || grid->empty()) {
    v.fail("grid", "must be an object of case keys by dotted path, each with its values", *grid);
    return;
  }
  std::vector<StudyCurve> combos{StudyCurve{"", json::object()}};
  for (const auto& [key, values] : grid->items()) {
    const std::string at = "/grid/" + key;
    checkCaseKey(json(key), at, v);
    std::vector<StudyCurve> next;
    for (const StudyCurve& prefix : combos) {
      for (const json& value : readValueList(values, at, false, v)) {
        StudyCurve c = prefix;
        c.label += (c.label.empty() ? "" : ", ") + gridLabel(key, value);
        c.settings[key] = value;
        next.push_back(c);
      }
    }
    combos = std::move(next);
  }
  plan.curves.insert(plan.curves.end(), combos.begin(), combos.end());
}

double gravityOf(const json& document) {
  const json* g = findPath(document, "gravity");
  return g && g->is_number() ? g->get<double>() : findKey("gravity")->fallback.get<double>();
}

void readCharacterization(const json& document, StudyPlan& plan, Validator& v) {
  const json* accelerations = memberOf(document, "accelerations");
  if (plan.kind != StudyKind::Characterization) {
    if (accelerations) v.fail("accelerations", "only a characterization has acceleration levels");
    return;
  }
  plan.steadyState.resolveBedForce = true;
  if (plan.baseCase.is_object()) {
    setCaseValue(plan.baseCase, "excitation.mode", "prescribed", plan.source + ": ");
    const json* signal = findPath(plan.baseCase, "excitation.signal");
    if (signal && *signal != "harmonic") {
      v.fail("base", "a characterization shakes the cavity harmonically: its base case's "
                     "excitation.signal must be harmonic", *signal);
    }
  }
  for (const StudyCurve& c : plan.curves) {
    for (const auto& [key, value] : c.settings.items()) {
      if (key != "excitation.amplitude") {
        v.fail("curves", "curve '" + c.label + "' sets " + key +
                             ": a characterization's curves set only excitation.amplitude (its "
                             "damper is the base case's)");
      }
    }
  }
  if (!accelerations) return;
  if (!plan.curves.empty()) v.fail("accelerations", "give accelerations or curves, not both");
  if (!(gravityOf(plan.baseCase) > 0.0)) {
    v.fail("accelerations", "Gamma = a w^2 / g needs gravity > 0: give amplitudes instead");
  }
  for (const double gamma :
       increasingValues(readValueList(*accelerations, "/accelerations", true, v),
                        "/accelerations", v)) {
    if (!(gamma > 0.0)) {
      v.fail("accelerations", "each Gamma = a w^2 / g must be positive", gamma);
      continue;
    }
    plan.curves.push_back(StudyCurve{"Gamma = " + formatValue(gamma), json::object(), gamma});
  }
}

void checkCurvesAgainstSweep(const json& caseOverrides, const StudyPlan& plan, Validator& v) {
  std::set<std::string> labels;
  for (const StudyCurve& c : plan.curves) {
    if (!labels.insert(c.label).second)
      v.fail("curves", "two curves are labelled '" + c.label + "'");
  }
  const auto sameKey = [](const std::string& a, const std::string& b) {
    return keyFamily(a) == keyFamily(b);
  };
  for (const auto& [path, value] : caseOverrides.items()) {
    bool swept = sameKey(path, plan.xKey) || sameKey(path, "excitation.frequency");
    for (const StudyCurve& c : plan.curves) {
      for (const auto& [key, setting] : c.settings.items()) swept = swept || sameKey(path, key);
    }
    if (swept) v.failAt("/set/" + path, "--set " + path + ": the study varies this key");
  }
  for (const StudyCurve& c : plan.curves) {
    for (const auto& [key, setting] : c.settings.items()) {
      if (sameKey(key, plan.xKey) || key == "excitation.frequency") {
        v.fail("curves", "curve '" + c.label + "' sets " + key + ", which the sweep sets");
      }
    }
  }
}

void checkEveryPoint(const StudyPlan& plan, Validator& v) {
  const bool peak = plan.kind == StudyKind::PeakOverFrequency;
  const std::vector<double> frequencies =
      peak ? std::vector<double>{plan.frequency.coarse.front(), plan.frequency.coarse.back()}
           : std::vector<double>{};
  for (const StudyCurve& curve : plan.curves) {
    int failures = 0;
    std::vector<std::string> first;
    for (const double xv : plan.xValues) {
      for (const double f : peak ? frequencies : std::vector<double>{pointFrequency(plan, xv)}) {
        try {
          resolveCase(pointCase(plan, curve, xv, f),
                      plan.source + " (curve '" + curve.label + "', " + plan.xKey + " = " +
                          formatValue(xv) + (peak ? ", f = " + formatValue(f) + " Hz" : "") + ")");
        } catch (const CaseError& e) {
          if (failures++ == 0) first = e.problems();
        }
      }
    }
    v.add(first);
    if (failures > 1) {
      v.fail("curves", "curve '" + curve.label + "': " + std::to_string(failures - 1) +
                           " more points fail the same way or another");
    }
  }
}

}  // namespace granudamp

#include "study_plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "case_loader.hpp"
#include "case_schema.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

// A fidelity preset fixes the case's time keys and the steady-state criterion; the study
// file and --set override any of them. Values and their reasons: docs/studies.md.
struct FidelityPreset {
  const char* name;
  json caseSettings;
  SteadyStateSettings steadyState;
  double frequencyTolerance;  // Hz
};

const std::vector<FidelityPreset>& presets() {
  static const std::vector<FidelityPreset> table = {
      {"preview",
       {{"time.step", "auto"}, {"time.steps_per_contact", 12}, {"time.settle", 0.2}},
       {3, 2, 0.01, 3.0},  // tolerance 1%, not 3%: from `granudamp bench` (docs/benchmarks.md)
       0.2},
      {"paper",
       {{"time.step", "auto"}, {"time.steps_per_contact", 50}, {"time.settle", 0.5}},
       {10, 3, 0.01, 20.0},
       0.02},
  };
  return table;
}

const FidelityPreset* findPreset(const std::string& name) {
  for (const FidelityPreset& p : presets()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

const std::vector<std::string> kStudyKeys = {"schema_version", "kind",      "title",
                                             "base",           "set",       "fidelity",
                                             "x",              "frequency", "curves",
                                             "grid",           "continuation", "steady_state"};

// Members of `set` and `grid` are dotted case paths themselves: memberKey marks their dots
// so that pointer() keeps them.
constexpr char kKeptDot = '\x01';
std::string memberKey(std::string key) {
  std::replace(key.begin(), key.end(), '.', kKeptDot);
  return key;
}

std::string pointer(const std::string& dotted) {
  std::string p = jsonPointer(dotted);
  std::replace(p.begin(), p.end(), kKeptDot, '.');
  return p;
}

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

class StudyValidator {
 public:
  explicit StudyValidator(std::string source) : source_(std::move(source)) {}

  void fail(const std::string& dotted, const std::string& rule, const json* value = nullptr) {
    problems_.push_back(source_ + ": " + pointer(dotted) + ": " + rule +
                        (value ? ", got " + shownValue(*value) : ""));
  }
  void add(const std::vector<std::string>& problems) {
    problems_.insert(problems_.end(), problems.begin(), problems.end());
  }
  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }

  // A list of values, or a range {from, to, step} / {from, to, count}; empty on error.
  std::vector<json> values(const json& v, const std::string& at, bool numeric) {
    std::vector<json> out;
    if (v.is_array()) {
      if (v.empty()) fail(at, "needs at least one value");
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (numeric && !v[i].is_number()) {
          fail(at + "." + std::to_string(i), "must be a number", &v[i]);
          return {};
        }
        if (!v[i].is_primitive() || v[i].is_null()) {
          fail(at + "." + std::to_string(i), "must be a number, string or boolean", &v[i]);
          return {};
        }
        out.push_back(v[i]);
      }
      return out;
    }
    if (!v.is_object()) {
      fail(at, "must be a list of values or a range {from, to, step or count}", &v);
      return {};
    }
    for (const auto& [key, value] : v.items()) {
      if (key != "from" && key != "to" && key != "step" && key != "count") {
        fail(at + "." + key, "unknown key; a range has from, to and step or count");
      }
    }
    const auto number = [&](const char* key) -> std::optional<double> {
      if (!v.contains(key)) return std::nullopt;
      if (!v[key].is_number()) {
        fail(at + "." + key, "must be a number", &v[key]);
        return std::nullopt;
      }
      return v[key].get<double>();
    };
    const auto from = number("from"), to = number("to"), step = number("step");
    if (!v.contains("from") || !v.contains("to")) {
      fail(at, "a range needs from and to");
      return {};
    }
    if (!from || !to) return {};
    if (v.contains("step") == v.contains("count")) {
      fail(at, "a range needs exactly one of step and count");
      return {};
    }
    if (*to < *from) {
      fail(at, "empty range: to (" + formatValue(*to) + ") is below from (" +
                   formatValue(*from) + ")");
      return {};
    }
    if (v.contains("count")) {
      if (!v["count"].is_number_integer() || v["count"].get<long>() < 1 ||
          v["count"].get<long>() > 10000) {
        fail(at + ".count", "must be an integer from 1 to 10000", &v["count"]);
        return {};
      }
      const long n = v["count"].get<long>();
      if (n == 1 && *to != *from) fail(at + ".count", "one value needs from = to");
      for (long i = 0; i < n; ++i) {
        out.push_back(n == 1 ? *from : *from + (*to - *from) * static_cast<double>(i) /
                                                   static_cast<double>(n - 1));
      }
      return out;
    }
    if (!step) return {};
    if (*step <= 0.0) {
      fail(at + ".step", "must be positive", &v["step"]);
      return {};
    }
    const double span = (*to - *from) / *step;
    if (span > 10000.0) {
      fail(at, "more than 10000 values");
      return {};
    }
    // from + i step (not accumulated), `to` included when it lies on the grid.
    const long n = static_cast<long>(std::floor(span + 1e-9)) + 1;
    for (long i = 0; i < n; ++i) out.push_back(*from + static_cast<double>(i) * *step);
    return out;
  }

  std::vector<double> increasing(const std::vector<json>& values, const std::string& at) {
    std::vector<double> out;
    for (const json& v : values) out.push_back(v.get<double>());
    for (std::size_t i = 1; i < out.size(); ++i) {
      if (!(out[i] > out[i - 1])) {
        fail(at, "values must increase");
        return {};
      }
    }
    return out;
  }

  // A {dotted case path: value} object, each path a case key.
  json settings(const json& v, const std::string& at) {
    if (!v.is_object()) {
      fail(at, "must be an object of case keys by dotted path", &v);
      return json::object();
    }
    json probe = json::object();
    for (const auto& [key, value] : v.items()) {
      try {
        setCaseValue(probe, key, value, source_ + ": " + pointer(at) + ": ");
      } catch (const CaseError& e) {
        add(e.problems());
      }
    }
    return v;
  }

  void caseKey(const json& v, const std::string& at) {
    if (!v.is_string()) {
      fail(at, "must name a case key by its dotted path", &v);
    } else if (!findKey(v.get<std::string>())) {
      fail(at, "not a case key", &v);
    }
  }

 private:
  std::string source_;
  std::vector<std::string> problems_;
};

const json* member(const json& object, const char* key) {
  return object.is_object() && object.contains(key) ? &object.at(key) : nullptr;
}

}  // namespace

bool isStudyDocument(const json& document) {
  return document.is_object() && document.contains("kind");
}

bool isStudyKey(const std::string& path) {
  const std::string head = path.substr(0, path.find('.'));
  return std::find(kStudyKeys.begin(), kStudyKeys.end(), head) != kStudyKeys.end();
}

const char* directionName(SweepDirection d) { return d == SweepDirection::Up ? "up" : "down"; }

std::string curveLabel(const StudyPlan& plan, int curve, SweepDirection d) {
  std::string label = plan.curves[curve].label;
  if (plan.directions.size() > 1) label += std::string(" (") + directionName(d) + ")";
  return label;
}

json pointCase(const StudyPlan& plan, const StudyCurve& curve, double x, double frequency) {
  json document = plan.baseCase;
  const std::string where = plan.source + ": ";
  for (const auto& [key, value] : curve.settings.items()) {
    setCaseValue(document, key, value, where);
  }
  setCaseValue(document, plan.xKey, x, where);
  setCaseValue(document, "excitation.frequency", frequency, where);
  return document;
}

StudyPlan resolveStudy(const json& input, const std::string& source,
                       const std::string& directory, const std::vector<std::string>& overrides) {
  StudyValidator v(source);
  if (!input.is_object()) {
    v.fail("", "a study must be a JSON object", &input);
    throw CaseError(v.problems());
  }
  json document = input;
  json caseOverrides = json::object();  // "--set" case keys: the last layer on the base
  for (const std::string& assignment : overrides) {
    const std::string where = source + ": --set " + assignment + ": ";
    auto [path, value] = parseAssignment(assignment, where);
    const std::string head = path.substr(0, path.find('.'));
    if (isStudyKey(path)) {
      if ((head == "set" || head == "grid") && path.size() > head.size()) {
        // Their members are case keys, dotted themselves.
        if (!document[head].is_object()) document[head] = json::object();
        document[head][path.substr(head.size() + 1)] = value;
        continue;
      }
      // A list replaces a range and a range bound replaces a list.
      for (const std::string axis : {"x", "frequency"}) {
        if (!document.contains(axis) || !document[axis].is_object()) continue;
        if (path == axis + ".values") {
          for (const char* bound : {"from", "to", "step", "count"}) document[axis].erase(bound);
        } else if (path == axis + ".from" || path == axis + ".to" || path == axis + ".step" ||
                   path == axis + ".count") {
          document[axis].erase("values");
        }
      }
      *locateKey(document, path, true) = value;
    } else if (findKey(path)) {
      caseOverrides[path] = value;
    } else {
      throw CaseError({where + "'" + path + "' is neither a study key (" + kStudyKeys.front() +
                       ", kind, ...) nor a case key"});
    }
  }

  for (const auto& [key, value] : document.items()) {
    if (std::find(kStudyKeys.begin(), kStudyKeys.end(), key) == kStudyKeys.end()) {
      v.fail(key, "unknown key; a study has schema_version, kind, title, base, set, fidelity, "
                  "x, frequency, curves, grid, continuation, steady_state");
    }
  }
  StudyPlan plan;
  plan.source = source;
  if (const json* version = member(document, "schema_version");
      version && *version != json(1)) {
    v.fail("schema_version", "must be 1", version);
  }
  const json* kind = member(document, "kind");
  if (!kind || !kind->is_string() ||
      (*kind != "frequency_response" && *kind != "peak_over_frequency")) {
    v.fail("kind", "must be \"frequency_response\" or \"peak_over_frequency\"", kind);
  } else {
    plan.kind = *kind == "frequency_response" ? StudyKind::FrequencyResponse
                                              : StudyKind::PeakOverFrequency;
  }
  const bool peak = plan.kind == StudyKind::PeakOverFrequency;
  if (const json* title = member(document, "title")) {
    if (title->is_string()) {
      plan.title = *title;
    } else {
      v.fail("title", "must be a string", title);
    }
  }

  // The base case, then the preset, then the study's own settings.
  json base;
  std::string baseName = "(inline)";
  const json* baseEntry = member(document, "base");
  if (!baseEntry) {
    v.fail("base", "required: a case file (relative to the study) or an inline case");
  } else if (baseEntry->is_string()) {
    baseName = baseEntry->get<std::string>();
    const std::filesystem::path file = std::filesystem::path(directory) / baseName;
    try {
      base = readJsonFile(file.string());
    } catch (const CaseError& e) {
      v.add(e.problems());
    }
  } else if (baseEntry->is_object()) {
    base = *baseEntry;
  } else {
    v.fail("base", "must be a file name or an inline case", baseEntry);
  }
  const json fidelityName = document.value("fidelity", json("preview"));
  const FidelityPreset* preset =
      fidelityName.is_string() ? findPreset(fidelityName.get<std::string>()) : nullptr;
  if (!preset) {
    v.fail("fidelity", "must be \"preview\" or \"paper\"", &fidelityName);
    preset = &presets().front();
  }
  plan.fidelity = preset->name;
  plan.steadyState = preset->steadyState;
  plan.frequency.tolerance = preset->frequencyTolerance;
  json studySettings = json::object();
  if (const json* set = member(document, "set")) studySettings = v.settings(*set, "set");
  if (base.is_object()) {
    for (const json& layer : {preset->caseSettings, studySettings, caseOverrides}) {
      for (const auto& [key, value] : layer.items()) {
        try {
          setCaseValue(base, key, value, source + ": /set: ");
        } catch (const CaseError& e) {
          v.add(e.problems());
        }
      }
    }
  }
  plan.baseCase = base;

  // The x axis.
  const json* x = member(document, "x");
  if (!x || !x->is_object()) {
    v.fail("x", "required: {key, values} or {key, from, to, step or count}", x);
  } else {
    const json* key = member(*x, "key");
    if (!key) {
      v.fail("x.key", "required: the dotted case path of the x axis");
    } else {
      v.caseKey(*key, "x.key");
      if (key->is_string()) plan.xKey = *key;
    }
    json range = *x;
    range.erase("key");
    const bool listed = range.contains("values");
    if (listed && range.size() > 1) v.fail("x", "give values or a range, not both");
    plan.xValues = v.increasing(v.values(listed ? range["values"] : range,
                                         listed ? "x.values" : "x", true),
                                "x");
  }
  if (!plan.xKey.empty()) {
    if (!peak && plan.xKey != "excitation.frequency") {
      v.fail("x.key", "a frequency_response sweeps excitation.frequency", x ? &x->at("key") : nullptr);
    }
    if (peak && plan.xKey == "excitation.frequency") {
      v.fail("x.key", "a peak_over_frequency searches the frequency itself; sweep another key");
    }
  }
  const json* frequency = member(document, "frequency");
  if (peak) {
    if (!frequency || !frequency->is_object()) {
      v.fail("frequency", "required: {from, to, step or count, tolerance} of the peak search",
             frequency);
    } else {
      json range = *frequency;
      if (range.contains("tolerance")) {
        if (!range["tolerance"].is_number() || range["tolerance"].get<double>() < 1e-4) {
          v.fail("frequency.tolerance", "must be at least 1e-4 (Hz)", &range["tolerance"]);
        } else {
          plan.frequency.tolerance = range["tolerance"];
        }
        range.erase("tolerance");
      }
      const bool listed = range.contains("values");
      plan.frequency.coarse = v.increasing(
          v.values(listed ? range["values"] : range, listed ? "frequency.values" : "frequency",
                   true),
          "frequency");
      if (!plan.frequency.coarse.empty() && plan.frequency.coarse.size() < 3) {
        v.fail("frequency", "needs at least 3 frequencies to bracket a peak");
      }
    }
  } else if (frequency) {
    v.fail("frequency", "only a peak_over_frequency study has a frequency search");
  }

  // Curves: named variants first, then every combination of the grid.
  if (const json* curves = member(document, "curves")) {
    if (!curves->is_array()) v.fail("curves", "must be a list of {label, set}", curves);
    for (std::size_t i = 0; curves->is_array() && i < curves->size(); ++i) {
      const json& c = (*curves)[i];
      const std::string at = "curves." + std::to_string(i);
      StudyCurve curve;
      if (!c.is_object() || !member(c, "label") || !c["label"].is_string()) {
        v.fail(at, "must be {label: string, set: {case keys}}", &c);
        continue;
      }
      for (const auto& [key, value] : c.items()) {
        if (key != "label" && key != "set") v.fail(at + "." + key, "unknown key; a curve has label and set");
      }
      curve.label = c["label"];
      curve.settings = c.contains("set") ? v.settings(c["set"], at + ".set") : json::object();
      plan.curves.push_back(curve);
    }
  }
  if (const json* grid = member(document, "grid")) {
    if (!grid->is_object() || grid->empty()) {
      v.fail("grid", "must be an object of case keys by dotted path, each with its values", grid);
    } else {
      std::vector<StudyCurve> combos{StudyCurve{"", json::object()}};
      for (const auto& [key, values] : grid->items()) {
        v.caseKey(json(key), "grid." + memberKey(key));
        std::vector<StudyCurve> next;
        for (const StudyCurve& prefix : combos) {
          for (const json& value : v.values(values, "grid." + memberKey(key), false)) {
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
  }
  if (plan.curves.empty()) plan.curves.push_back(StudyCurve{"base case", json::object()});
  std::set<std::string> labels;
  for (const StudyCurve& c : plan.curves) {
    if (!labels.insert(c.label).second) v.fail("curves", "two curves are labelled '" + c.label + "'");
  }

  // Swept keys belong to the sweep: a --set on one of them, or on its alternative (count
  // and mass_ratio, alpha and restitution), would be silently lost. Curves must not set the
  // keys the sweep sets itself.
  const auto sameKey = [](const std::string& a, const std::string& b) {
    const auto family = [](const std::string& k) -> std::string {
      if (const char* other = alternativeKey(k)) return std::min(k, std::string(other));
      for (const char* m : {"cavity.material", "particles.material"}) {
        if (k.rfind(m, 0) == 0) return m;
      }
      return k;
    };
    return family(a) == family(b);
  };
  for (const auto& [path, value] : caseOverrides.items()) {
    bool swept = sameKey(path, plan.xKey) || sameKey(path, "excitation.frequency");
    for (const StudyCurve& c : plan.curves) {
      for (const auto& [key, setting] : c.settings.items()) swept = swept || sameKey(path, key);
    }
    if (swept) {
      v.fail("set." + memberKey(path), "--set " + path + ": the study varies this key");
    }
  }
  for (const StudyCurve& c : plan.curves) {
    for (const auto& [key, setting] : c.settings.items()) {
      if (sameKey(key, plan.xKey) || key == "excitation.frequency") {
        v.fail("curves", "curve '" + c.label + "' sets " + key + ", which the sweep sets");
      }
    }
  }

  plan.directions = {SweepDirection::Up};
  if (const json* c = member(document, "continuation")) {
    if (!c->is_object()) {
      v.fail("continuation", "must be {enabled, direction}", c);
    } else {
      for (const auto& [key, value] : c->items()) {
        if (key == "enabled") {
          if (value.is_boolean()) {
            plan.continuation = value;
          } else {
            v.fail("continuation.enabled", "must be true or false", &value);
          }
        } else if (key == "direction") {
          if (value == "up") {
            plan.directions = {SweepDirection::Up};
          } else if (value == "down") {
            plan.directions = {SweepDirection::Down};
          } else if (value == "both") {
            plan.directions = {SweepDirection::Up, SweepDirection::Down};
          } else {
            v.fail("continuation.direction", "must be \"up\", \"down\" or \"both\"", &value);
          }
        } else {
          v.fail("continuation." + key, "unknown key; continuation has enabled and direction");
        }
      }
    }
  }
  // Without continuation a point does not depend on the sweep's direction: one suffices.
  if (!plan.continuation) plan.directions = {SweepDirection::Up};
  if (const json* s = member(document, "steady_state")) {
    if (!s->is_object()) v.fail("steady_state", "must be an object", s);
    const json& entries = s->is_object() ? *s : json::object();
    for (const auto& [key, value] : entries.items()) {
      const std::string at = "steady_state." + key;
      const bool integer = value.is_number_integer();
      if (key == "block_periods") {
        if (!integer || value.get<long>() < 1 || value.get<long>() > 1000) {
          v.fail(at, "must be an integer from 1 to 1000", &value);
        } else {
          plan.steadyState.blockPeriods = value.get<int>();
        }
      } else if (key == "blocks") {
        if (!integer || value.get<long>() < 2 || value.get<long>() > 100) {
          v.fail(at, "must be an integer from 2 to 100", &value);
        } else {
          plan.steadyState.blocks = value.get<int>();
        }
      } else if (key == "tolerance") {
        if (!value.is_number() || value.get<double>() <= 0.0 || value.get<double>() >= 1.0) {
          v.fail(at, "must be a number above 0 and below 1", &value);
        } else {
          plan.steadyState.tolerance = value;
        }
      } else if (key == "max_time") {
        if (!value.is_number() || value.get<double>() <= 0.0) {
          v.fail(at, "must be a positive number (s)", &value);
        } else {
          plan.steadyState.maxTime = value;
        }
      } else {
        v.fail(at, "unknown key; steady_state has block_periods, blocks, tolerance, max_time");
      }
    }
  }
  if (!v.ok()) throw CaseError(v.problems());

  // Every point's case must resolve before anything runs: check each curve at each x and
  // at the ends of the frequency search.
  const std::vector<double> frequencies =
      peak ? std::vector<double>{plan.frequency.coarse.front(), plan.frequency.coarse.back()}
           : std::vector<double>{};
  for (const StudyCurve& curve : plan.curves) {
    int failures = 0;
    std::vector<std::string> first;
    for (const double xv : plan.xValues) {
      for (const double f : peak ? frequencies : std::vector<double>{xv}) {
        try {
          resolveCase(pointCase(plan, curve, xv, f),
                      source + " (curve '" + curve.label + "', " + plan.xKey + " = " +
                          formatValue(xv) + (peak ? ", f = " + formatValue(f) + " Hz" : "") +
                          ")");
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
  if (!v.ok()) throw CaseError(v.problems());

  json curvesJson = json::array();
  for (const StudyCurve& c : plan.curves) {
    curvesJson.push_back({{"label", c.label}, {"set", c.settings}});
  }
  const SteadyStateSettings& ss = plan.steadyState;
  plan.resolved = {
      {"schema_version", 1},
      {"kind", peak ? "peak_over_frequency" : "frequency_response"},
      {"title", plan.title},
      {"base", baseName},
      {"base_case", plan.baseCase},
      {"fidelity", plan.fidelity},
      {"x", {{"key", plan.xKey}, {"values", plan.xValues}}},
      {"curves", curvesJson},
      {"continuation",
       {{"enabled", plan.continuation},
        {"direction", plan.directions.size() == 2 ? "both" : directionName(plan.directions[0])}}},
      {"steady_state",
       {{"block_periods", ss.blockPeriods},
        {"blocks", ss.blocks},
        {"tolerance", ss.tolerance},
        {"max_time", ss.maxTime}}},
  };
  if (peak) {
    plan.resolved["frequency"] = {{"values", plan.frequency.coarse},
                                  {"tolerance", plan.frequency.tolerance}};
  }
  return plan;
}

StudyPlan loadStudy(const std::string& path, const std::vector<std::string>& overrides) {
  const json document = readJsonFile(path);
  return resolveStudy(document, path, std::filesystem::path(path).parent_path().string(),
                      overrides);
}

}  // namespace granudamp

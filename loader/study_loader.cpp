#include "study_loader.hpp"

#include <algorithm>
#include <filesystem>

#include "case_loader.hpp"
#include "case_schema.hpp"
#include "study_curves.hpp"
#include "study_schema.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

// A rule said with the value when there is one (a missing key has none).
void failWith(Validator& v, const std::string& dotted, const std::string& rule, const json* value) {
  if (value) {
    v.fail(dotted, rule, *value);
  } else {
    v.fail(dotted, rule);
  }
}

// A --set on a study key edits the document; `set.KEY` and `grid.KEY` name case keys
// (dotted themselves). A list replaces a range and a range bound replaces a list.
void setStudyValue(json& document, const std::string& path, const json& value) {
  const std::string head = path.substr(0, path.find('.'));
  if ((head == "set" || head == "grid") && path.size() > head.size()) {
    if (!document[head].is_object()) document[head] = json::object();
    document[head][path.substr(head.size() + 1)] = value;
    return;
  }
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
}

// Applies the study keys of --set to the document; returns the case keys, the last layer on
// the base case.
json routeOverrides(json& document, const std::vector<std::string>& overrides,
                    const std::string& source) {
  json caseOverrides = json::object();
  for (const std::string& assignment : overrides) {
    const std::string where = source + ": --set " + assignment + ": ";
    auto [path, value] = parseAssignment(assignment, where);
    if (isStudyKey(path)) {
      setStudyValue(document, path, value);
    } else if (findKey(path)) {
      caseOverrides[path] = value;
    } else {
      throw CaseError({where + "'" + path +
                       "' is neither a study key (schema_version, kind, ...) nor a case key"});
    }
  }
  return caseOverrides;
}

void readHeader(const json& document, StudyPlan& plan, Validator& v) {
  if (const json* version = memberOf(document, "schema_version")) {
    v.checkMember("", "schema_version", *version);
  }
  const json* kind = memberOf(document, "kind");
  if (!kind) {
    v.fail("kind", studySchema().find("kind")->rule);
  } else if (v.checkMember("", "kind", *kind)) {
    plan.kind = *kind == "frequency_response" ? StudyKind::FrequencyResponse
                : *kind == "sweep"              ? StudyKind::Sweep
                : *kind == "characterization"   ? StudyKind::Characterization
                                                : StudyKind::PeakOverFrequency;
  }
  if (const json* title = memberOf(document, "title")) {
    if (v.checkMember("", "title", *title)) plan.title = *title;
  }
}

// The base case document, and how the study names it ("(inline)" or the file).
std::pair<json, std::string> readBase(const json& document, const std::string& directory,
                                      Validator& v) {
  const json* entry = memberOf(document, "base");
  if (!entry) {
    v.fail("base", "required: a case file (relative to the study) or an inline case");
  } else if (entry->is_string()) {
    const std::string name = entry->get<std::string>();
    try {
      return {readJsonFile((std::filesystem::path(directory) / name).string()), name};
    } catch (const CaseError& e) {
      v.add(e.problems());
    }
    return {json(), name};
  } else if (entry->is_object()) {
    return {*entry, "(inline)"};
  } else {
    v.fail("base", "must be a file name or an inline case", *entry);
  }
  return {json(), "(inline)"};
}

// The base case, then the preset, then the study's own settings, then --set's case keys;
// returns how the study names the base.
std::string readBaseCase(const json& document, const std::string& directory,
                         const json& caseOverrides, StudyPlan& plan, Validator& v) {
  auto [base, name] = readBase(document, directory, v);
  const json fidelity = document.value("fidelity", studySchema().find("fidelity")->fallback);
  const FidelityPreset& preset = v.checkMember("", "fidelity", fidelity)
                                     ? *findPreset(fidelity.get<std::string>())
                                     : fidelityPresets().front();
  plan.fidelity = preset.name;
  plan.steadyState = preset.steadyState;
  plan.frequency.tolerance = preset.frequencyTolerance;
  plan.energyBalanceLimit = preset.energyBalanceLimit;
  plan.leastStepsPerContact = preset.leastStepsPerContact;
  json studySettings = json::object();
  if (const json* set = memberOf(document, "set")) studySettings = caseSettings(*set, "/set", v);
  if (base.is_object()) {
    for (const json& layer : {preset.caseSettings, studySettings, caseOverrides}) {
      for (const auto& [key, value] : layer.items()) {
        try {
          setCaseValue(base, key, value, v.source() + ": /set: ");
        } catch (const CaseError& e) {
          v.add(e.problems());
        }
      }
    }
  }
  plan.baseCase = base;
  return name;
}

void readXAxis(const json& document, StudyPlan& plan, Validator& v) {
  const bool peak = plan.kind == StudyKind::PeakOverFrequency;
  const json* x = memberOf(document, "x");
  if (!x || !x->is_object()) {
    failWith(v, "x", "required: {key, values} or {key, from, to, step or count}", x);
    return;
  }
  const json* key = memberOf(*x, "key");
  if (!key) {
    v.fail("x.key", "required: the dotted case path of the x axis");
  } else {
    checkCaseKey(*key, "/x/key", v);
    if (key->is_string()) plan.xKey = *key;
  }
  json range = *x;
  range.erase("key");
  const bool listed = range.contains("values");
  if (listed && range.size() > 1) v.fail("x", "give values or a range, not both");
  plan.xValues = increasingValues(
      readValueList(listed ? range["values"] : range, listed ? "/x/values" : "/x", true, v), "/x",
      v);
  if (plan.xKey.empty()) return;
  if (sweepsFrequency(plan.kind) && plan.xKey != "excitation.frequency") {
    v.fail("x.key", std::string("a ") + studyKindName(plan.kind) +
                        " sweeps excitation.frequency; a sweep sweeps another key",
           x->at("key"));
  }
  if (!sweepsFrequency(plan.kind) && plan.xKey == "excitation.frequency") {
    v.fail("x.key", std::string("a ") + studyKindName(plan.kind) +
                        " does not sweep the frequency; a frequency_response does");
  }
}

void readFrequencySearch(const json& document, StudyPlan& plan, Validator& v) {
  const json* frequency = memberOf(document, "frequency");
  if (plan.kind != StudyKind::PeakOverFrequency) {
    if (frequency) v.fail("frequency", "only a peak_over_frequency study has a frequency search");
    return;
  }
  if (!frequency || !frequency->is_object()) {
    failWith(v, "frequency", "required: {from, to, step or count, tolerance} of the peak search",
             frequency);
    return;
  }
  json range = *frequency;
  if (range.contains("tolerance")) {
    if (!range["tolerance"].is_number() || range["tolerance"].get<double>() < 1e-4) {
      v.fail("frequency.tolerance", "must be at least 1e-4 (Hz)", range["tolerance"]);
    } else {
      plan.frequency.tolerance = range["tolerance"];
    }
    range.erase("tolerance");
  }
  const bool listed = range.contains("values");
  plan.frequency.coarse =
      increasingValues(readValueList(listed ? range["values"] : range,
                                     listed ? "/frequency/values" : "/frequency", true, v),
                       "/frequency", v);
  if (!plan.frequency.coarse.empty() && plan.frequency.coarse.size() < 3) {
    v.fail("frequency", "needs at least 3 frequencies to bracket a peak");
  }
}

// A frequency response's peak refinement: on by default, its tolerance a fifth of the grid's
// mean spacing (sub-grid, a handful of golden sections from the grid's bracket) but no finer
// than the fidelity's peak tolerance (the preset's `frequency.tolerance`, set before): at
// preview's 5% a resonance top is flat within the intervals over about 0.2 Hz, and probes
// closer than that cost a point each and narrow nothing.
void readPeakRefinement(const json& document, StudyPlan& plan, Validator& v) {
  const json* peak = memberOf(document, "peak");
  if (plan.kind != StudyKind::FrequencyResponse) {
    if (peak) v.fail("peak", "only a frequency_response refines its curves' peaks");
    return;
  }
  plan.refinePeaks = studySchema().find("peak.refine")->fallback.get<bool>();
  if (plan.xValues.size() >= 2) {
    plan.frequency.tolerance =
        std::max(plan.frequency.tolerance, (plan.xValues.back() - plan.xValues.front()) /
                                               static_cast<double>(plan.xValues.size() - 1) / 5.0);
  }
  if (!peak || !v.checkIsObject("peak", *peak)) return;
  for (const auto& [key, value] : peak->items()) {
    if (!v.checkMember("peak", key, value)) continue;
    if (key == "refine") {
      plan.refinePeaks = value;
    } else {
      plan.frequency.tolerance = value;
    }
  }
}

std::vector<SweepDirection> directionsNamed(const json& name) {
  if (name == "both") return {SweepDirection::Up, SweepDirection::Down};
  return {name == "up" ? SweepDirection::Up : SweepDirection::Down};
}

// Defaults from the study schema, then the study's own.
void readContinuation(const json& document, StudyPlan& plan, Validator& v) {
  plan.continuation = studySchema().find("continuation.enabled")->fallback.get<bool>();
  plan.directions = directionsNamed(studySchema().find("continuation.direction")->fallback);
  const json* c = memberOf(document, "continuation");
  if (c && v.checkIsObject("continuation", *c)) {
    for (const auto& [key, value] : c->items()) {
      if (!v.checkMember("continuation", key, value)) continue;
      if (key == "enabled") {
        plan.continuation = value;
      } else {
        plan.directions = directionsNamed(value);
      }
    }
  }
  // Without continuation a point does not depend on the sweep's direction: one suffices.
  if (!plan.continuation) plan.directions = {SweepDirection::Up};
}

void readSteadyState(const json& document, StudyPlan& plan, Validator& v) {
  const json* s = memberOf(document, "steady_state");
  if (!s || !v.checkIsObject("steady_state", *s)) return;
  SteadyStateSettings& ss = plan.steadyState;
  for (const auto& [key, value] : s->items()) {
    if (key == "tolerance") {  // the criterion before intervals (issue 15)
      v.fail("steady_state.tolerance",
             "no longer a key: a point now stops when its confidence interval is narrow "
             "enough; set steady_state.precision (relative half-width, e.g. 0.03) instead");
      continue;
    }
    if (!v.checkMember("steady_state", key, value)) continue;
    for (const SteadyStateKey& k : steadyStateKeys()) {
      if (key == k.name) setSteadyStateValue(ss, k, value);
    }
  }
}

// The study with its defaults filled in.
void fillResolved(StudyPlan& plan, const std::string& baseName) {
  const bool peak = plan.kind == StudyKind::PeakOverFrequency;
  json curvesJson = json::array();
  for (const StudyCurve& c : plan.curves) {
    curvesJson.push_back({{"label", c.label}, {"set", c.settings}});
  }
  json& r = plan.resolved;
  r["schema_version"] = 1;
  r["kind"] = studyKindName(plan.kind);
  r["title"] = plan.title;
  r["base"] = baseName;
  r["base_case"] = plan.baseCase;
  r["fidelity"] = plan.fidelity;
  r["x"] = {{"key", plan.xKey}, {"values", plan.xValues}};
  r["curves"] = curvesJson;
  r["continuation"] = {
      {"enabled", plan.continuation},
      {"direction", plan.directions.size() == 2 ? "both" : directionName(plan.directions[0])}};
  r["steady_state"] = steadyStateJson(plan.steadyState);
  if (peak) {
    r["frequency"] = {{"values", plan.frequency.coarse}, {"tolerance", plan.frequency.tolerance}};
  }
  if (plan.kind == StudyKind::FrequencyResponse) {
    r["peak"] = {{"refine", plan.refinePeaks}, {"tolerance", plan.frequency.tolerance}};
  }
}

}  // namespace

bool isStudyDocument(const json& document) {
  return document.is_object() && document.contains("kind");
}

bool isStudyKey(const std::string& path) {
  const std::string head = path.substr(0, path.find('.'));
  return studySchema().find(head) || studySchema().isSection(head);
}

const char* directionName(SweepDirection d) { return d == SweepDirection::Up ? "up" : "down"; }

const char* studyKindName(StudyKind kind) {
  switch (kind) {
    case StudyKind::PeakOverFrequency: return "peak_over_frequency";
    case StudyKind::Sweep: return "sweep";
    case StudyKind::Characterization: return "characterization";
    case StudyKind::FrequencyResponse: break;
  }
  return "frequency_response";
}

double pointFrequency(const StudyPlan& plan, double x) {
  switch (plan.kind) {
    case StudyKind::Sweep: return plan.sweepFrequency;
    case StudyKind::PeakOverFrequency: return plan.frequency.coarse.front();
    case StudyKind::FrequencyResponse:
    case StudyKind::Characterization: break;
  }
  return x;
}

json pointCase(const StudyPlan& plan, const StudyCurve& curve, double x, double frequency) {
  json document = plan.baseCase;
  const std::string where = plan.source + ": ";
  for (const auto& [key, value] : curve.settings.items()) {
    setCaseValue(document, key, value, where);
  }
  setCaseValue(document, plan.xKey, x, where);
  setCaseValue(document, "excitation.frequency", frequency, where);
  if (curve.acceleration > 0.0) {
    const double w = 2.0 * M_PI * frequency;
    setCaseValue(document, "excitation.amplitude", curve.acceleration * gravityOf(document) / (w * w),
                 where);
  }
  return document;
}

StudyPlan resolveStudy(const json& input, const std::string& source, const std::string& directory,
                       const std::vector<std::string>& overrides) {
  Validator v(studySchema(), source);
  if (!input.is_object()) {
    v.fail("", "a study must be a JSON object", input);
    v.throwIfFailed();
  }
  json document = input;
  const json caseOverrides = routeOverrides(document, overrides, source);
  v.checkKeysKnown(document, "");
  StudyPlan plan;
  plan.source = source;
  readHeader(document, plan, v);
  const std::string baseName = readBaseCase(document, directory, caseOverrides, plan, v);
  readXAxis(document, plan, v);
  if (const json* f = plan.baseCase.is_object() ? locateKey(plan.baseCase, "excitation.frequency", false)
                                                 : nullptr;
      f && f->is_number()) {
    plan.sweepFrequency = f->get<double>();
  } else {
    plan.sweepFrequency = Excitation{}.frequency;
  }
  readFrequencySearch(document, plan, v);
  readCurves(document, plan, v);
  readGrid(document, plan, v);
  readCharacterization(document, plan, v);
  if (plan.curves.empty()) plan.curves.push_back(StudyCurve{"base case", json::object()});
  checkCurvesAgainstSweep(caseOverrides, plan, v);
  readContinuation(document, plan, v);
  readPeakRefinement(document, plan, v);
  readSteadyState(document, plan, v);
  v.throwIfFailed();
  checkEveryPoint(plan, v);
  v.throwIfFailed();
  fillResolved(plan, baseName);
  return plan;
}

StudyPlan loadStudy(const std::string& path, const std::vector<std::string>& overrides) {
  const json document = readJsonFile(path);
  return resolveStudy(document, path, std::filesystem::path(path).parent_path().string(),
                      overrides);
}

}  // namespace granudamp

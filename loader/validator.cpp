#include "validator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "material_library.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::string joinedPath(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

std::string quotedList(const std::vector<std::string>& words) {
  std::string list;
  for (const std::string& w : words) list += (list.empty() ? "\"" : ", \"") + w + "\"";
  return list;
}

std::string unitNote(const KeySpec& k) {
  return k.unit.empty() || k.unit == "-" ? "" : " (" + k.unit + ")";
}

std::string rangeRule(const KeySpec& k) {
  std::string rule;
  if (k.min) rule += std::string(k.minExclusive ? "> " : ">= ") + formatValue(*k.min);
  if (k.max) {
    rule += std::string(rule.empty() ? "" : " and ") + (k.maxExclusive ? "< " : "<= ") +
            formatValue(*k.max);
  }
  return rule;
}

bool isWholeNumber(const KeySpec& k, const json& v) {
  if (v.is_number_integer()) return true;
  return !k.integerLiteral && v.is_number_float() && std::isfinite(v.get<double>()) &&
         std::floor(v.get<double>()) == v.get<double>();
}

}  // namespace

CaseError::CaseError(std::vector<std::string> problems)
    : std::runtime_error(joinLines(problems)), problems_(std::move(problems)) {}

std::string jsonPointer(const std::string& dotted) {
  std::string p = "/" + dotted;
  std::replace(p.begin(), p.end(), '.', '/');
  return p;
}

std::string shownValue(const json& value) {
  std::string s = value.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 60) s.replace(57, std::string::npos, "...");
  return s;
}

Validator::Validator(const Schema& schema, std::string source)
    : schema_(schema), source_(std::move(source)) {}

void Validator::fail(const std::string& dotted, const std::string& message) {
  failAt(jsonPointer(dotted), message);
}

void Validator::fail(const std::string& dotted, const std::string& rule, const json& value) {
  failAt(jsonPointer(dotted), rule, value);
}

void Validator::failAt(const std::string& pointer, const std::string& message) {
  problems_.push_back(source_ + ": " + pointer + ": " + message);
}

void Validator::failAt(const std::string& pointer, const std::string& rule, const json& value) {
  failAt(pointer, rule + ", got " + shownValue(value));
}

void Validator::add(const std::vector<std::string>& problems) {
  problems_.insert(problems_.end(), problems.begin(), problems.end());
}

void Validator::throwIfFailed() const {
  if (!ok()) throw CaseError(problems_);
}

void Validator::checkObject(const json& object, const std::string& section) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    checkMember(section, it.key(), it.value());
  }
}

void Validator::checkKeysKnown(const json& object, const std::string& section) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string path = joinedPath(section, it.key());
    if (refusedDottedKey(section, it.key()) || schema_.find(path) || schema_.isSection(path)) {
      continue;
    }
    reportUnknown(section, it.key());
  }
}

bool Validator::checkMember(const std::string& section, const std::string& key, const json& value) {
  if (refusedDottedKey(section, key)) return false;
  const std::string path = joinedPath(section, key);
  if (const KeySpec* spec = schema_.find(path)) return checkValue(*spec, value);
  if (schema_.isSection(path)) {
    if (!checkIsObject(path, value)) return false;
    const std::size_t before = problems_.size();
    checkObject(value, path);
    return problems_.size() == before;
  }
  reportUnknown(section, key);
  return false;
}

void Validator::reportUnknown(const std::string& section, const std::string& key) {
  fail(joinedPath(section, key), "unknown key; " + schema_.unknownKeyHint(key, section));
}

bool Validator::checkIsObject(const std::string& section, const json& value) {
  if (value.is_object()) return true;
  fail(section, schema_.objectRule(section), value);
  return false;
}

bool Validator::refusedDottedKey(const std::string& section, const std::string& key) {
  if (key.find('.') == std::string::npos) return false;
  if (schema_.dottedKeyRule().empty()) {
    reportUnknown(section, key);  // "a.b" names no key, even where "a" holds a "b"
  } else {
    failAt((section.empty() ? "" : jsonPointer(section)) + "/" + key, schema_.dottedKeyRule());
  }
  return true;
}

bool Validator::checkValue(const KeySpec& k, const json& v) {
  if (k.type == KeyType::Material) return checkMaterial(k, v);
  const std::string problem = typeProblem(k, v);
  if (problem.empty()) return true;
  if (k.rule.empty()) {
    fail(k.path, problem);
  } else {
    fail(k.path, k.rule, v);
  }
  return false;
}

std::string Validator::typeProblem(const KeySpec& k, const json& v) const {
  const std::string got = ", got " + shownValue(v);
  switch (k.type) {
    case KeyType::NumberOrAuto:
      if (v.is_string() && v.get<std::string>() == "auto") return "";
      if (!v.is_number()) return "must be a number (" + k.unit + ") or \"auto\"" + got;
      return rangeProblem(k, v);
    case KeyType::NumberOrFalse:
      if (v.is_boolean() && !v.get<bool>()) return "";
      if (!v.is_number()) return "must be a number" + unitNote(k) + " or false (none)" + got;
      return rangeProblem(k, v);
    case KeyType::Number:
      if (!v.is_number()) return "must be a number" + unitNote(k) + got;
      return rangeProblem(k, v);
    case KeyType::Integer:
      if (!isWholeNumber(k, v)) return "must be an integer" + got;
      return rangeProblem(k, v);
    case KeyType::String:
      if (k.choices.empty()) return v.is_string() ? "" : "must be a string" + got;
      if (!v.is_string() ||
          std::find(k.choices.begin(), k.choices.end(), v.get<std::string>()) == k.choices.end()) {
        return "must be one of " + quotedList(k.choices) + got;
      }
      return "";
    case KeyType::Boolean:
      return v.is_boolean() ? "" : "must be true or false" + got;
    case KeyType::Material:
    case KeyType::Structured:
      return "";
  }
  return "";
}

std::string Validator::rangeProblem(const KeySpec& k, const json& v) const {
  const double x = v.get<double>();
  if (!std::isfinite(x)) return "must be finite, got " + shownValue(v);
  const bool low = k.min && (k.minExclusive ? x <= *k.min : x < *k.min);
  const bool high = k.max && (k.maxExclusive ? x >= *k.max : x > *k.max);
  if (low || high) return "must be " + rangeRule(k) + ", got " + shownValue(v);
  return "";
}

bool Validator::checkMaterial(const KeySpec& k, const json& v) {
  const std::size_t before = problems_.size();
  if (v.is_string()) {
    if (!findMaterial(v.get<std::string>())) {
      std::vector<std::string> names;
      for (const NamedMaterial& m : materialLibrary()) names.push_back(m.name);
      fail(k.path, "unknown material; the library has " + quotedList(names) +
                       ", or give an object {density, youngs_modulus, poisson_ratio}, got " +
                       shownValue(v));
    }
  } else if (v.is_object()) {
    checkObject(v, k.path);
    for (const char* member : {"density", "youngs_modulus", "poisson_ratio"}) {
      if (!v.contains(member)) fail(k.path + "." + member, "missing (required in a material)");
    }
  } else {
    fail(k.path, "must be a material name or an object, got " + shownValue(v));
  }
  return problems_.size() == before;
}

}  // namespace granudamp

#pragma once
// Every case key: its type, unit, default and allowed range. The single source for
// validation, defaults and the reference in docs/case_reference.md (a test keeps them in step).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace granudamp {

enum class KeyType {
  Number,
  Integer,
  String,        // one of `choices`
  NumberOrAuto,  // a number or the string "auto"
  Material,      // a library name or an object {density, youngs_modulus, poisson_ratio}
  Boolean,
};

struct KeySpec {
  KeySpec(std::string path_, KeyType type_, nlohmann::json fallback_, std::string unit_,
          std::string doc_)
      : path(std::move(path_)), type(type_), fallback(std::move(fallback_)),
        unit(std::move(unit_)), doc(std::move(doc_)) {}

  std::string path;        // dotted, e.g. "cavity.length"
  KeyType type;
  nlohmann::json fallback;  // default; null: no default (optional key or derived)
  std::string unit;
  std::string doc;
  std::optional<double> min;  // numbers: lower bound
  bool minExclusive = false;
  std::optional<double> max;  // numbers: upper bound
  bool maxExclusive = false;
  std::vector<std::string> choices;  // strings
};

const std::vector<KeySpec>& caseSchema();
const KeySpec* findKey(const std::string& path);
// Object paths that hold keys ("primary", "particles.material" when an object, ...).
bool isSection(const std::string& path);
// Known keys directly below `section` ("" for the top level), for suggestions.
std::vector<std::string> keysBelow(const std::string& section);

}  // namespace granudamp

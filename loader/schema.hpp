#pragma once
// A file format's keys as data: each key's type, unit, default and allowed range. The case
// file (case_schema), the study file (study_schema) and the design file (design_schema) are
// each one table of these, checked by the one Validator (validator.hpp).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace granudamp {

enum class KeyType {
  Number,
  Integer,
  String,        // one of `choices`, or any string when there are none
  NumberOrAuto,  // a number or the string "auto"
  NumberOrFalse,  // a number, or false for "none"
  Material,      // a library name or an object {density, youngs_modulus, poisson_ratio}
  Boolean,
  Structured,  // any JSON: its reader checks it (a study's ranges, curves, base case)
};

struct KeySpec {
  KeySpec(std::string path_, KeyType type_, nlohmann::json fallback_, std::string unit_,
          std::string doc_)
      : path(std::move(path_)),
        type(type_),
        fallback(std::move(fallback_)),
        unit(std::move(unit_)),
        doc(std::move(doc_)) {}

  std::string path;  // dotted, e.g. "cavity.length"
  KeyType type;
  nlohmann::json fallback;  // default; null: no default (optional key or derived)
  std::string unit;
  std::string doc;
  std::optional<double> min;  // numbers: lower bound
  bool minExclusive = false;
  std::optional<double> max;  // numbers: upper bound
  bool maxExclusive = false;
  std::vector<std::string> choices;  // strings
  bool integerLiteral = false;       // Integer: written as one (2, not 2.0), as study files want
  // The rule in one phrase ("must be an integer from 1 to 1000"), said instead of the type's
  // own wording when the value breaks it; empty: the type's wording.
  std::string rule;
  // A pair of keys that exclude each other (particles.count, particles.mass_ratio): the other
  // one, and the default that applies when neither is given (null: none).
  std::string alternative;
  nlohmann::json fallbackWithoutAlternative;
};

// An object that holds keys, where its wording differs from the generic one.
struct SchemaSection {
  std::string path;
  std::string knownKeys;   // "continuation has enabled and direction", said when no key is near
  std::string objectRule;  // "must be {enabled, direction}", when the value is no object
};

// Table builders, for the rows of a schema.
KeySpec numberKey(std::string path, nlohmann::json fallback, std::string unit, std::string doc,
                  double min, bool exclusive);
KeySpec optionalNumberKey(std::string path, std::string unit, std::string doc, double min,
                          bool exclusive);  // no default
KeySpec positiveOrAutoKey(std::string path, std::string unit, std::string doc);
KeySpec integerKey(std::string path, nlohmann::json fallback, std::string doc, double min,
                   double max);
KeySpec choiceKey(std::string path, nlohmann::json fallback, std::vector<std::string> choices,
                  std::string doc);
// An integer written as one (2, not 2.0), with its rule; no default.
KeySpec literalInteger(std::string path, std::string doc, double min, double max,
                       std::string rule);
// Any JSON, checked by the file's reader; no default.
KeySpec structured(std::string path, std::string unit, std::string doc);
KeySpec withMax(KeySpec k, double max, bool exclusive);
KeySpec withRule(KeySpec k, std::string rule);

class Schema {
 public:
  Schema(std::vector<KeySpec> keys, std::vector<SchemaSection> sections, std::string dottedKeyRule);

  const KeySpec* find(const std::string& path) const;
  // Object paths that hold keys ("primary", "particles.material" when an object, ...).
  bool isSection(const std::string& path) const;
  // Known keys directly below `section` ("" for the top level), in table order.
  std::vector<std::string> keysBelow(const std::string& section) const;
  // "did you mean 'cavity.length'?" for the nearest known key, or the known keys when none
  // is near.
  std::string unknownKeyHint(const std::string& key, const std::string& section) const;
  // The known keys of `section`, as said when no key is near: its own wording, or the list.
  std::string knownKeys(const std::string& section) const;
  // What a section's value must be when it is not an object.
  std::string objectRule(const std::string& section) const;
  // Said for a key name with a '.' in it; empty: such a key is merely unknown.
  const std::string& dottedKeyRule() const { return dottedKeyRule_; }

  std::vector<KeySpec>::const_iterator begin() const { return keys_.begin(); }
  std::vector<KeySpec>::const_iterator end() const { return keys_.end(); }

 private:
  const SchemaSection* section(const std::string& path) const;

  std::vector<KeySpec> keys_;
  std::vector<SchemaSection> sections_;
  std::string dottedKeyRule_;
};

}  // namespace granudamp

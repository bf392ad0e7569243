#pragma once
// The one checker of case, study and design files against their schema (schema.hpp). Every
// problem is collected and reported at once as "SOURCE: /json/pointer: rule, got VALUE";
// nothing runs on a bad file.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "number_format.hpp"
#include "schema.hpp"

namespace granudamp {

class CaseError : public std::runtime_error {
 public:
  explicit CaseError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Pieces of error messages, shared by the case, study and design loaders.
std::string jsonPointer(const std::string& dotted);   // "a.b" -> "/a/b"
std::string shownValue(const nlohmann::json& value);  // compact JSON, cut at 60 characters

class Validator {
 public:
  Validator(const Schema& schema, std::string source);

  // Problems at a dotted path (shown as a JSON pointer) or at a JSON pointer itself (for
  // paths whose members hold dots, such as a study's grid of case keys).
  void fail(const std::string& dotted, const std::string& message);
  void fail(const std::string& dotted, const std::string& rule, const nlohmann::json& value);
  void failAt(const std::string& pointer, const std::string& message);
  void failAt(const std::string& pointer, const std::string& rule, const nlohmann::json& value);
  void add(const std::vector<std::string>& problems);

  // Every key of `object` (at `section`, "" for the top level), sections recursively.
  void checkObject(const nlohmann::json& object, const std::string& section);
  // The keys of `object` only, not their values (a study reads and checks each in turn).
  void checkKeysKnown(const nlohmann::json& object, const std::string& section);
  // One member `key` of `section`: known and valid (a section recursively); false after
  // reporting why not.
  bool checkMember(const std::string& section, const std::string& key, const nlohmann::json& value);
  // A section's value is an object; false after reporting the section's rule.
  bool checkIsObject(const std::string& section, const nlohmann::json& value);
  // One value against its key's rule; false after reporting why not.
  bool checkValue(const KeySpec& k, const nlohmann::json& v);

  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }
  const std::string& source() const { return source_; }
  void throwIfFailed() const;

 private:
  // The type's own wording of what is wrong with `v`, or "" when nothing is.
  std::string typeProblem(const KeySpec& k, const nlohmann::json& v) const;
  std::string rangeProblem(const KeySpec& k, const nlohmann::json& v) const;
  bool checkMaterial(const KeySpec& k, const nlohmann::json& v);
  // A key name with a '.' (never a key): reported, with the schema's rule for such names
  // where it has one; false for a name without a '.'.
  bool refusedDottedKey(const std::string& section, const std::string& key);
  void reportUnknown(const std::string& section, const std::string& key);

  const Schema& schema_;
  std::string source_;
  std::vector<std::string> problems_;
};

}  // namespace granudamp

#pragma once
// A case document (JSON) read from its file and edited by dotted path, as --set, a study's
// layers and a design's variables edit it; its keys are checked against the case schema.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace granudamp {

// Reads and parses a JSON file; syntax errors carry line:column.
nlohmann::json readJsonFile(const std::string& path);
// Sets one key of a case document by its dotted path (an unknown path is a CaseError that
// starts with `where`); setting count or mass_ratio (alpha or restitution) drops the other;
// null removes the key, so that its default applies.
void setCaseValue(nlohmann::json& document, const std::string& path,
                  const nlohmann::json& value, const std::string& where);
// The other key of a pair of alternatives (count and mass_ratio, alpha and restitution), or
// nullptr.
const char* alternativeKey(const std::string& path);
// The member at a dotted path of a JSON document; with `create`, made (with the objects on
// the way) when missing; otherwise nullptr when missing.
nlohmann::json* locateKey(nlohmann::json& document, const std::string& dotted, bool create);
// Splits "PATH=VALUE" (VALUE parsed as JSON, else taken as a string).
std::pair<std::string, nlohmann::json> parseAssignment(const std::string& assignment,
                                                       const std::string& where);
// Applies "PATH=VALUE" (VALUE parsed as JSON, else taken as a string) to a case document;
// `source` names the case file in messages.
void applyOverride(nlohmann::json& document, const std::string& assignment,
                   const std::string& source);

}  // namespace granudamp

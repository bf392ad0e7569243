#pragma once
// Case files (JSON) into a resolved engine Scene. Every problem is collected and reported at
// once as "SOURCE: /json/pointer: rule, got VALUE" (validator.hpp); nothing runs on a bad case.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "output_settings.hpp"
#include "scene.hpp"
#include "validator.hpp"

namespace granudamp {

// Numbers that follow from the case and are worth showing (validate, result.json).
struct DerivedValues {
  int particleCount = 0;
  double particleMass = 0.0;   // kg
  double massRatio = 0.0;      // N m / M
  double alpha = 0.0;
  double restitution = 1.0;
  double stiffnessParticle = 0.0;  // N/m^1.5, as used
  double stiffnessWall = 0.0;
  double contactTime = 0.0;    // s, shortest Hertz contact time at time.impact_speed
  double stepLimit = 0.0;      // s, contact time / 10
  double timeStep = 0.0;       // s, as used
  int placementCapacity = 0;
};

struct LoadedCase {
  std::string source;
  nlohmann::json resolved;  // the case with every default filled in (itself a valid case)
  Scene scene;
  DerivedValues derived;
  OutputSettings output;
};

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
// Validates and resolves; `source` names the file in messages.
LoadedCase resolveCase(const nlohmann::json& document, const std::string& source);
// readJsonFile + applyOverride for each + resolveCase.
LoadedCase loadCase(const std::string& path, const std::vector<std::string>& overrides);

nlohmann::json derivedToJson(const DerivedValues& d);

}  // namespace granudamp

#pragma once
// Case files (JSON) into a resolved engine Scene. Every problem is collected and reported at
// once as "SOURCE: /json/pointer: rule, got VALUE" (validator.hpp); nothing runs on a bad case.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case_document.hpp"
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

// Validates and resolves; `source` names the file in messages.
LoadedCase resolveCase(const nlohmann::json& document, const std::string& source);
// readJsonFile + applyOverride for each + resolveCase.
LoadedCase loadCase(const std::string& path, const std::vector<std::string>& overrides);

nlohmann::json derivedToJson(const DerivedValues& d);

}  // namespace granudamp

#pragma once
// What a finished run's numbers say about the model's validity: a run goes on where the
// physics is out of its depth (it may be what the user wants to see), but it says so. Each
// warning has a code, a message, the value and the limit it crossed (docs/physics.md,
// "Warnings").
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"

namespace granudamp {

struct RunWarning {
  std::string code, message;
  double value = 0.0, limit = 0.0;
};

// Thresholds (docs/physics.md gives the reasons).
inline constexpr double kHertzOverlapLimit = 0.05;        // of a radius
inline constexpr double kLeastStepsPerContact = 10.0;     // the step limit's rule
inline constexpr double kEnergyBalanceLimit = 1e-3;       // relative
inline constexpr double kStiffnessMaterialFactor = 2.0;   // given against the material's

// The measured numbers the warnings look at (a run's RunResult, a study point's outcome).
struct RunFacts {
  double maxOverlapRatio = 0.0;     // overlap / radius, worst over the run
  double energyBalanceError = 0.0;  // relative
  int particlesOutside = 0;
  // A study's fidelity may allow more (FidelityPreset).
  double energyBalanceLimit = kEnergyBalanceLimit;
  double leastStepsPerContact = kLeastStepsPerContact;
  // A study point: whether it reached its precision, and its interval's relative half-width
  // and the precision asked; none for a fixed run.
  std::optional<bool> reachedPrecision;
  double relativeHalfWidth = 0.0, precision = 0.0;
};

std::vector<RunWarning> runWarnings(const LoadedCase& loaded, const RunFacts& facts);
nlohmann::json warningsJson(const std::vector<RunWarning>& warnings);

}  // namespace granudamp

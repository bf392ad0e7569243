#pragma once
// The service of `granudamp predict` and granudamp.predict: a characterization's map applied
// to a structure study (study/prediction.hpp), written as a study's report (report.json with
// points and curves, STEM.png), beside the coupled study's curves when one is given.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granudamp {

struct PredictionRecord {
  nlohmann::json report;
  std::string reportPath, png;
};

// Bad input (no characterization, no frequency response, a point outside the map, an
// unreadable comparison) throws CaseError or BadInput before anything is written.
// compareDir: a coupled study's --out of the same structure, or empty.
PredictionRecord predictInto(const std::string& characterizationDir,
                             const std::string& structurePath,
                             const std::vector<std::string>& overrides, const std::string& outDir,
                             const std::string& compareDir);

}  // namespace granudamp

#pragma once
// What the stability suite's files share (tests/stability_*_test.cpp): Table 1's case with
// settings changed, the loader's refusal as text, a measured value in the test report, and
// the placement lattice's capacity. GRANUDAMP_CASES is the cases folder.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "case_loader.hpp"
#include "number_format.hpp"

namespace granudamp::testing {

inline nlohmann::json table1() { return readJsonFile(GRANUDAMP_CASES "/table1.json"); }

inline nlohmann::json with(nlohmann::json document, const nlohmann::json& settings) {
  for (const auto& [path, value] : settings.items()) setCaseValue(document, path, value, "test");
  return document;
}

// The loader's refusal, all problems in one string ("" when the case is accepted).
inline std::string refusal(const nlohmann::json& document) {
  try {
    resolveCase(document, "hard.json");
  } catch (const CaseError& e) {
    std::string text;
    for (const std::string& line : e.problems()) text += line + "\n";
    return text;
  }
  return "";
}

// A measured value in the test report (--gtest_output=json:FILE), for the record.
inline void record(const std::string& name, double value) {
  ::testing::Test::RecordProperty(name, formatValue(value, 4));
}

// The most particles the placement lattice of a case's cavity holds (from the refusal of more).
inline int latticeCapacity(const nlohmann::json& document) {
  const std::string full = refusal(with(document, {{"particles.count", 100000}}));
  const std::string lead = "the placement lattice holds ";
  EXPECT_NE(full.find(lead), std::string::npos) << full;
  return std::stoi(full.substr(full.find(lead) + lead.size()));
}

}  // namespace granudamp::testing

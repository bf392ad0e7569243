// loader/study_loader: a study file checked by the validator (did-you-mean, each key's rule,
// the old criterion named) and every steady_state key read into its setting.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "study_loader.hpp"
#include "validator.hpp"

namespace granudamp {
namespace {

// The study file is checked by the case loader's validator: a misspelled key gets the
// nearest known key, at the top level and inside a section.
std::string studyProblems(const nlohmann::json& study) {
  try {
    resolveStudy(study, "study.json", ".", {});
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json smallStudy() {
  return {{"kind", "frequency_response"},
          {"base", nlohmann::json::object()},
          {"x", {{"key", "excitation.frequency"}, {"values", {10.0, 11.0}}}}};
}

TEST(StudyFile, MisspelledKeyGetsTheNearestKey) {
  nlohmann::json study = smallStudy();
  study["stedy_state"] = {{"tolerance", 0.1}};
  EXPECT_EQ(studyProblems(study),
            "study.json: /stedy_state: unknown key; did you mean 'steady_state'?");
  study = smallStudy();
  study["continuation"] = {{"enabeld", false}};
  EXPECT_EQ(studyProblems(study),
            "study.json: /continuation/enabeld: unknown key; did you mean "
            "'continuation.enabled'?");
}

TEST(StudyFile, UnknownKeyFarFromAnyListsTheKnownOnes) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"convergence_window", 3}};
  EXPECT_EQ(studyProblems(study),
            "study.json: /steady_state/convergence_window: unknown key; steady_state has "
            "block_periods, blocks, precision, confidence, starts, rigid_start, resonance_time, "
            "max_time");
}

TEST(StudyFile, StudyKeysKeepTheirOwnRules) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"blocks", 20.0}};  // an integer written as one
  study["fidelity"] = "fast";
  EXPECT_EQ(studyProblems(study),
            "study.json: /fidelity: must be \"preview\" or \"paper\", got \"fast\"\n"
            "study.json: /steady_state/blocks: must be an integer from 10 to 100000, got 20.0");
}

TEST(StudyFile, IntervalKeysAreCheckedAndTheOldCriterionIsNamed) {
  const auto problem = [](const char* key, nlohmann::json value) {
    nlohmann::json study = smallStudy();
    study["steady_state"] = {{key, value}};
    return studyProblems(study);
  };
  const struct {
    const char* key;
    double value;
    const char* rule;  // empty: accepted
  } cases[] = {
      {"precision", 0.0, "must be a number above 0 and at most 0.5, got 0.0"},
      {"precision", 0.6, "must be a number above 0 and at most 0.5, got 0.6"},
      {"precision", 0.5, ""},
      {"confidence", 1.0, "must be a number above 0.5 and below 1, got 1.0"},
      {"confidence", 0.5, "must be a number above 0.5 and below 1, got 0.5"},
  };
  for (const auto& c : cases) {
    const std::string expected =
        *c.rule ? "study.json: /steady_state/" + std::string(c.key) + ": " + c.rule : "";
    EXPECT_EQ(problem(c.key, c.value), expected) << c.key << " " << c.value;
  }
  EXPECT_EQ(problem("starts", 0),
            "study.json: /steady_state/starts: must be an integer from 1 to 64, got 0");
  EXPECT_EQ(problem("tolerance", 0.01),
            "study.json: /steady_state/tolerance: no longer a key: a point now stops when its "
            "confidence interval is narrow enough; set steady_state.precision (relative "
            "half-width, e.g. 0.03) instead");
}

// Each steady_state key lands in its own setting and is written back under its own name:
// the one table (study_schema.hpp) wires all of them, so a crossed pair would show here.
TEST(StudyFile, EverySteadyStateKeyIsReadIntoItsSettingAndWrittenBack) {
  nlohmann::json study = smallStudy();
  study["steady_state"] = {{"block_periods", 3}, {"blocks", 17},         {"precision", 0.04},
                           {"confidence", 0.9},  {"starts", 5},          {"rigid_start", false},
                           {"resonance_time", 7.5}, {"max_time", 12.5}};
  const StudyPlan plan = resolveStudy(study, "study.json", ".", {});
  const SteadyStateSettings& s = plan.steadyState;
  EXPECT_EQ(s.blockPeriods, 3);
  EXPECT_EQ(s.blocks, 17);
  EXPECT_EQ(s.precision, 0.04);
  EXPECT_EQ(s.confidence, 0.9);
  EXPECT_EQ(s.starts, 5);
  EXPECT_FALSE(s.rigidStart);
  EXPECT_EQ(s.resonanceTime, 7.5);
  EXPECT_EQ(s.maxTime, 12.5);
  EXPECT_EQ(plan.resolved["steady_state"], study["steady_state"]);
}

// A characterization: its levels make its curves (each point's amplitude from Gamma and f),
// its cavity is prescribed whatever the base case's mode, and what it cannot mean is refused.
TEST(StudyFile, CharacterizationLevelsAreCurvesAndItsCavityIsPrescribed) {
  nlohmann::json study = smallStudy();
  study["kind"] = "characterization";
  study["accelerations"] = {0.5, 2.0};
  const StudyPlan plan = resolveStudy(study, "study.json", ".", {});
  ASSERT_EQ(plan.curves.size(), 2u);
  EXPECT_EQ(plan.curves[1].label, "Gamma = 2");
  EXPECT_TRUE(plan.steadyState.resolveBedForce);
  const nlohmann::json point = pointCase(plan, plan.curves[1], 10.0, 10.0);
  EXPECT_EQ(point["excitation"]["mode"], "prescribed");
  const double w = 2.0 * M_PI * 10.0;
  EXPECT_NEAR(point["excitation"]["amplitude"].get<double>(), 2.0 * 9.81 / (w * w), 1e-15);

  nlohmann::json both = study;
  both["curves"] = {{{"label", "a"}, {"set", {{"excitation.amplitude", 0.001}}}}};
  EXPECT_NE(studyProblems(both).find("/accelerations: give accelerations or curves, not both"),
            std::string::npos);
  nlohmann::json other = study;
  other.erase("accelerations");
  other["curves"] = {{{"label", "a"}, {"set", {{"particles.count", 10}}}}};
  EXPECT_NE(studyProblems(other).find("curve 'a' sets particles.count: a characterization's "
                                      "curves set only excitation.amplitude"),
            std::string::npos);
  nlohmann::json negative = study;
  negative["accelerations"] = {-1.0};
  EXPECT_NE(studyProblems(negative).find("must be positive"), std::string::npos);
  nlohmann::json response = smallStudy();
  response["accelerations"] = {1.0};
  EXPECT_NE(studyProblems(response).find("only a characterization has acceleration levels"),
            std::string::npos);
}

}  // namespace
}  // namespace granudamp

// The warnings a run's numbers raise (report/run_warnings): each past its limit, none below.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "case_loader.hpp"
#include "run_warnings.hpp"
#include "study_schema.hpp"

namespace granudamp {
namespace {

// The warnings that come from a run's numbers, at and past their limits: each code once, its
// value and limit, nothing below the limits. (The case's own warnings are run_verb_test.cpp's.)
TEST(RunWarnings, MeasuredNumbersPastTheirLimitsAreNamedWithValueAndLimit) {
  const LoadedCase loaded = resolveCase(nlohmann::json{{"schema_version", 1}}, "warnings test");
  RunFacts quiet;
  quiet.maxOverlapRatio = kHertzOverlapLimit;
  quiet.energyBalanceError = kEnergyBalanceLimit;
  quiet.reachedPrecision = true;
  EXPECT_TRUE(runWarnings(loaded, quiet).empty());
  RunFacts loud = quiet;
  loud.maxOverlapRatio = 0.08;
  loud.energyBalanceError = 2e-3;
  loud.particlesOutside = 3;
  loud.reachedPrecision = false;
  loud.relativeHalfWidth = 0.07;
  loud.precision = 0.03;
  std::map<std::string, RunWarning> byCode;
  for (const RunWarning& w : runWarnings(loaded, loud)) {
    EXPECT_TRUE(byCode.emplace(w.code, w).second) << w.code << " twice";
  }
  ASSERT_EQ(byCode.count("hertz_overlap"), 1u);
  EXPECT_EQ(byCode["hertz_overlap"].value, 0.08);
  EXPECT_EQ(byCode["hertz_overlap"].limit, kHertzOverlapLimit);
  ASSERT_EQ(byCode.count("energy_balance"), 1u);
  EXPECT_EQ(byCode["energy_balance"].value, 2e-3);
  ASSERT_EQ(byCode.count("particles_escaped"), 1u);
  EXPECT_EQ(byCode["particles_escaped"].value, 3.0);
  EXPECT_EQ(byCode["particles_escaped"].message, "3 particles left the cavity");
  ASSERT_EQ(byCode.count("not_precise"), 1u);
  EXPECT_EQ(byCode["not_precise"].value, 0.07);
  EXPECT_EQ(byCode["not_precise"].limit, 0.03);
}

// A study at preview takes the preset's limits: its 8 steps a contact leave the ledger off by
// up to 1% (the paper's figures: 0.8% at worst), which is the fidelity's choice, not a fault
// of the point; past them it warns, with the preset's limit. The step rule likewise: impacts
// of 9 steps are preview's own, of 7 are faster than it assumed.
TEST(RunWarnings, AStudysFidelityMovesTheLimitsOfItsOwnStep) {
  const LoadedCase loaded = resolveCase(
      nlohmann::json{{"schema_version", 1}, {"time", {{"steps_per_contact", 8}}}}, "warnings test");
  const FidelityPreset& preview = *findPreset("preview");
  ASSERT_TRUE(preview.energyBalanceLimit && preview.leastStepsPerContact);
  const auto warnings = [&](double energyError, double overlapRatio, bool previewLimits) {
    RunFacts f;
    f.energyBalanceError = energyError;
    f.maxOverlapRatio = overlapRatio;
    if (previewLimits) {
      f.energyBalanceLimit = *preview.energyBalanceLimit;
      f.leastStepsPerContact = *preview.leastStepsPerContact;
    }
    std::map<std::string, RunWarning> byCode;
    for (const RunWarning& w : runWarnings(loaded, f)) byCode.emplace(w.code, w);
    return byCode;
  };
  EXPECT_EQ(warnings(8e-3, 0.0, true).count("energy_balance"), 0u);
  EXPECT_EQ(warnings(8e-3, 0.0, false).count("energy_balance"), 1u);
  const auto loud = warnings(1.5e-2, 0.0, true);
  ASSERT_EQ(loud.count("energy_balance"), 1u);
  EXPECT_EQ(loud.at("energy_balance").limit, 1e-2);
  // The overlap whose impact lasts `steps`: a Hertz impact's time goes as v^(-1/5) and its
  // overlap as v^(4/5), so steps as overlap^(-1/4), from one probe under the run's limit.
  const auto probe = warnings(0.0, 0.05, false);
  ASSERT_EQ(probe.count("steps_per_contact"), 1u);
  const double probeSteps = probe.at("steps_per_contact").value;
  const auto overlapFor = [&](double steps) { return 0.05 * std::pow(probeSteps / steps, 4.0); };
  EXPECT_NEAR(warnings(0.0, overlapFor(9.0), false).at("steps_per_contact").value, 9.0, 1e-6);
  EXPECT_EQ(warnings(0.0, overlapFor(9.0), true).count("steps_per_contact"), 0u);
  const auto fast = warnings(0.0, overlapFor(7.0), true);
  ASSERT_EQ(fast.count("steps_per_contact"), 1u);
  EXPECT_EQ(fast.at("steps_per_contact").limit, 8.0);
}

}  // namespace
}  // namespace granudamp

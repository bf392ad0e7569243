// The warnings a run's numbers raise (report/run_warnings): each past its limit, none below.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "case_loader.hpp"
#include "run_warnings.hpp"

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

}  // namespace
}  // namespace granudamp

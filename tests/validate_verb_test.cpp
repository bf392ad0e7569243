// `granudamp validate` end to end: the resolved case, --set, every problem at once, refused
// trajectory options, a missing file and a bad command line (exit 2, the exact texts).
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "quick_case.hpp"

namespace {

using namespace granudamp_test;

TEST_F(ValidateVerb, ValidatePrintsResolvedCaseThatValidatesAgain) {
  const std::string minimal = write("minimal.json", R"({"particles": {"mass_ratio": 0.092}})");
  const Outcome o = granudamp("validate " + minimal);
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json resolved = nlohmann::json::parse(o.out);
  EXPECT_EQ(resolved["cavity"]["length"], 0.058);
  EXPECT_EQ(resolved["contact"]["alpha"], 0.077);
  EXPECT_EQ(resolved["time"]["window"], 2.0);
  EXPECT_FALSE(resolved["particles"].contains("count"));
  const std::string again = write("resolved.json", o.out);
  EXPECT_EQ(granudamp("validate " + again).exitCode, 0);
  EXPECT_NE(o.err.find("\"particle_count\":200"), std::string::npos) << o.err;
}

// The modes are the structure: no first-mode keys filled in beside them.
TEST_F(ValidateVerb, ResolvedCaseShowsTheModesAlone) {
  const Outcome o = granudamp("validate " + std::string(GRANUDAMP_CASES) +
                              "/cantilever_two_modes.json");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json primary = nlohmann::json::parse(o.out)["primary"];
  ASSERT_EQ(primary["modes"].size(), 2u);
  EXPECT_EQ(primary["modes"][1]["participation"], -0.867872);
  EXPECT_FALSE(primary.contains("mass"));
  EXPECT_FALSE(primary.contains("damping"));
  EXPECT_EQ(granudamp("validate " + write("resolved.json", o.out)).exitCode, 0);
}

TEST_F(ValidateVerb, SetMaterialMemberStartsFromTheDefaultMaterial) {
  const Outcome o = granudamp("validate " + write("empty.json", "{}") +
                              " --set particles.material.density=2000");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json m = nlohmann::json::parse(o.out)["particles"]["material"];
  EXPECT_EQ(m["density"], 2000);
  EXPECT_EQ(m["youngs_modulus"], 3.2e9);  // acrylic's
  EXPECT_EQ(m["poisson_ratio"], 0.35);
}

TEST_F(ValidateVerb, SetOverridesAndReplacesTheAlternative) {
  const std::string base = write("base.json", R"({"particles": {"count": 10}})");
  const Outcome o = granudamp("validate " + base +
                              " --set particles.mass_ratio=0.092 --set excitation.mode=prescribed");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json resolved = nlohmann::json::parse(o.out);
  EXPECT_FALSE(resolved["particles"].contains("count"));
  EXPECT_EQ(resolved["particles"]["mass_ratio"], 0.092);
  EXPECT_EQ(resolved["excitation"]["mode"], "prescribed");
}

TEST_F(ValidateVerb, ReportsEveryProblemAtOnce) {
  const std::string file =
      write("case.json", R"({"primary": {"mass": 0, "stifness": 3}, "gravity": "down"})");
  const Outcome o = granudamp("validate " + file);
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("/primary/mass: must be > 0, got 0"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/primary/stifness: unknown key"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/gravity: must be a number (m/s^2), got \"down\""), std::string::npos)
      << o.err;
}

TEST_F(ValidateVerb, TrajectoryOptionsThatRecordNothingAreRefused) {
  const Outcome o = granudamp("validate " + quickCase() + " --set output.trajectory.enabled=true" +
                              " --set output.trajectory.interval=1");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("/output/trajectory/interval: frames are 1 s apart, longer than the "
                       "recorded span"), std::string::npos) << o.err;
}

TEST_F(ValidateVerb, MissingFileAndBadCommandLine) {
  Outcome o = granudamp("validate " + (dir_ / "absent.json").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("absent.json: cannot open the file for reading"), std::string::npos);
  o = granudamp("validate " + dir_.string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find(dir_.string() + ": not a regular file"), std::string::npos) << o.err;
  o = granudamp("run " + quickCase());  // no --out
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("--out is required"), std::string::npos) << o.err;
  o = granudamp("frobnicate");
  EXPECT_EQ(o.exitCode, 2);
}

}  // namespace

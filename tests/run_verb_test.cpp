// `granudamp run` end to end: result.json's keys, bad case files (exit 2, the exact message,
// nothing written), an unwritable --out, runs stopped with a diagnosis, the warnings of a run out
// of its depth (--strict), and a recorded trajectory rendered.
#include <nlohmann/json.hpp>

#include <cmath>

#include "cli_fixture.hpp"
#include "quick_case.hpp"

namespace {

using namespace granudamp_test;

TEST_F(RunVerb, RunWritesResultWithContractKeys) {
  const Outcome o = granudamp("run " + quickCase() + " --out " + (dir_ / "run").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  std::ifstream in(dir_ / "run" / "result.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  for (const char* key :
       {"rms_displacement", "max_displacement", "measurement_window", "power_input",
        "energy_balance_error", "particle_count", "steps", "time_step", "wall_seconds",
        "particle_steps_per_second", "max_overlap_ratio", "particles_outside", "active_terms",
        "threads", "contact_kernel"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["particle_count"], 20);
  EXPECT_EQ(r["threads"], 1);  // below 4,000 particles a run keeps one thread
  EXPECT_EQ(r["particles_outside"], 0);
  EXPECT_EQ(r["steps"], 110000);
  EXPECT_GT(r["rms_displacement"].get<double>(), 0.0);
  EXPECT_NEAR(r["measurement_window"][1].get<double>() - r["measurement_window"][0].get<double>(),
              1.0 / 11.2, 1e-6);  // one whole period fits in 0.1 s, to the nearest 2 us step
}

// primary.modes of one mode {M, k, c, 1, 1} is primary.mass, stiffness, damping: the same bits.
TEST_F(RunVerb, OneModeListIsThePrimarysBits) {
  const std::string table1 = std::string(GRANUDAMP_CASES) + "/table1.json";
  nlohmann::json document = nlohmann::json::parse(slurp(table1));
  document["primary"] = {{"modes", {{{"mass", 0.293}, {"stiffness", 1602.7}, {"damping", 0.116},
                                     {"shape", 1}, {"participation", 1}}}}};
  const fs::path file = dir_ / "one_mode.json";
  std::ofstream(file) << document.dump();
  const std::string settings = quickCase().substr(table1.size());
  ASSERT_EQ(granudamp("run " + quickCase() + " --out " + (dir_ / "primary").string()).exitCode, 0);
  const Outcome o =
      granudamp("run " + file.string() + settings + " --out " + (dir_ / "modes").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json primary = nlohmann::json::parse(slurp(dir_ / "primary" / "result.json"));
  const nlohmann::json modes = nlohmann::json::parse(slurp(dir_ / "modes" / "result.json"));
  EXPECT_EQ(modes["state_hash"], primary["state_hash"]);
  EXPECT_EQ(modes["rms_displacement"], primary["rms_displacement"]);
}

struct BadCase {
  const char* name;
  const char* caseText;  // written to case.json
  const char* extraArgs;
  const char* expectedError;  // "FILE" stands for the case file's path
};

class BadInput : public CliTest, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadInput, ExitsTwoWithTheExactMessageAndWritesNothing) {
  const BadCase& c = GetParam();
  const std::string file = write("case.json", c.caseText);
  const fs::path out = dir_ / "out";
  const Outcome o = granudamp("run " + file + " --out " + out.string() + " " + c.extraArgs);
  EXPECT_EQ(o.exitCode, 2);
  std::string expected = c.expectedError;
  const std::size_t at = expected.find("FILE");
  if (at != std::string::npos) expected.replace(at, 4, file);
  EXPECT_NE(o.err.find(expected), std::string::npos) << "stderr was:\n" << o.err;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Messages, BadInput,
    ::testing::Values(
        BadCase{"MalformedJson", "{\n  \"primary\": {\"mass\": 0.293,\n  \"stiffness\" 5}\n}\n", "",
                "FILE:3:15: JSON syntax error: syntax error while parsing object separator - "
                "unexpected number literal; expected ':'"},
        BadCase{"MisspeltKey", R"({"cavity": {"lenght": 0.07}})", "",
                "FILE: /cavity/lenght: unknown key; did you mean 'cavity.length'?"},
        BadCase{"WrongType", R"({"particles": {"count": "many"}})", "",
                "FILE: /particles/count: must be an integer, got \"many\""},
        BadCase{"NonPositive", R"({"primary": {"mass": -1}})", "",
                "FILE: /primary/mass: must be > 0, got -1"},
        BadCase{"NonFinite", "{}", "--set time.duration=1e999",
                "FILE: --set time.duration=1e999: the value is not a finite number"},
        BadCase{"NotANumber", "{}", "--set time.step=NaN",
                "FILE: /time/step: must be a number (s) or \"auto\", got \"NaN\""},
        BadCase{"AlphaAndRestitution", R"({"contact": {"alpha": 0.1, "restitution": 0.9}})", "",
                "FILE: /contact: give either alpha or restitution, not both"},
        BadCase{"TooManyParticles", R"({"particles": {"count": 400}})", "",
                "FILE: /particles/count: 400 particles of radius 0.003 m do not fit: the "
                "placement lattice holds 393"},
        BadCase{"DottedKeyName", R"({"cavity.length": 0.5})", "",
                "FILE: /cavity.length: a key name cannot hold '.'; nest objects instead"},
        BadCase{"NonPositiveStep", "{}", "--set time.step=0", "FILE: /time/step: must be > 0, got 0"},
        BadCase{"NoThreads", "{}", "--threads 0", "--threads: Value 0 not in range 1 to 1024"},
        BadCase{"RestitutionBeyondAlphaRange", "{}", "--set contact.restitution=1e-3",
                "FILE: /contact/restitution: implies alpha = "},
        BadCase{"DefaultWindowTooShort", R"({"time": {"duration": 0.1}})", "",
                "FILE: /time/duration: half of it (the default time.window) must hold at least "
                "one excitation period (0.0892857 s), got 0.1"},
        BadCase{"StepAboveLimit",
                R"({"time": {"step": 5e-5},
                    "contact": {"stiffness_particle": 1e7, "stiffness_wall": 1.3e7}})",
                "",
                "FILE: /time/step: must be at most 1.09341e-05 s (10 steps per Hertz contact "
                "time, 0.000109341 s at time.impact_speed 1 m/s); 2.18682e-06 s (50 steps) is "
                "accurate, or use \"auto\"; got 5e-05"},
        BadCase{"UnknownSetPath", "{}", "--set cavity.lenght=0.07",
                "FILE: --set cavity.lenght=0.07: 'cavity.lenght' unknown key; did you mean "
                "'cavity.length'?"},
        // Found by the fuzzer: a bare --set word is kept as a string, and one that is not
        // UTF-8 could not be written out (an uncaught JSON error, exit 1).
        BadCase{"SetValueNotUtf8", "{}", "--set \"particles.material=$(printf '\\351t\\216')\"",
                "FILE: --set particles.material=\351t\216: not valid UTF-8"},
        BadCase{"UnknownMaterial", R"({"particles": {"material": "gold"}})", "",
                "FILE: /particles/material: unknown material; the library has \"acrylic\", "
                "\"lead\", \"sus304\", \"steel\""},
        BadCase{"WindowShorterThanPeriod", R"({"time": {"window": 0.05}})", "",
                "FILE: /time/window: must hold at least one excitation period (0.0892857 s), "
                "got 0.05"}),
    [](const ::testing::TestParamInfo<BadCase>& param) { return std::string(param.param.name); });

TEST_F(RunVerb, UnwritableOutIsBadInput) {
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const bool rootIgnoresPermissions = ::geteuid() == 0;
  const std::string target =
      rootIgnoresPermissions ? "/proc/granudamp-out" : (locked / "out").string();
  const Outcome o = granudamp("run " + quickCase() + " --out " + target);
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("--out " + target + ": cannot create the directory"), std::string::npos)
      << o.err;
}

// Escapes provoked: walls a million times softer than Table 1's, so the bed sinks into the
// floor (a sphere's weight needs 12 mm of overlap, four radii). A centre past a wall is an
// overlap above a radius, past any overlap limit the loader accepts (at most 1), so the run
// stops with the diagnosis, naming the floor and the remedy, before particles_outside
// could count an escape in a finished run (the warning's own test is report_test's).
TEST_F(RunVerb, ParticlesSinkingThroughTheFloorStopTheRunWithTheFloorNamed) {
  const fs::path out = dir_ / "escaped";
  const Outcome o = granudamp("run " + quickCase() +
                              " --set contact.stiffness_wall=10 --set limits.max_overlap_ratio=1"
                              " --out " + out.string());
  EXPECT_EQ(o.exitCode, 1) << o.err;
  EXPECT_NE(o.err.find("floor (y = 0)"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("the contacts are too soft"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
}

// A run goes on where the model is out of its depth and says so; --strict makes that exit 1
// (after writing everything). Lead spheres with Table 1's stiffness: not lead's contact.
// Contacts 50 times softer than Table 1's: overlaps past Hertz's small strains.
TEST_F(RunVerb, RunOutOfItsDepthSaysSoAndStrictFails) {
  const std::string lead = quickCase() + " --set particles.material=lead";
  const Outcome o = granudamp("run " + lead + " --out " + (dir_ / "lead").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json r = nlohmann::json::parse(slurp(dir_ / "lead" / "result.json"));
  ASSERT_EQ(r["warnings"].size(), 2u) << r["warnings"].dump();
  const nlohmann::json& particle = r["warnings"][0];
  EXPECT_EQ(particle["code"], "stiffness_material");
  // Table 1's 1e7 against lead's E = 16 GPa, nu = 0.44 (eq. (6): 5.12e8): 0.0195.
  EXPECT_NEAR(particle["value"].get<double>(), 1e7 / 5.12e8, 1e-4);
  EXPECT_EQ(particle["limit"], 2.0);
  EXPECT_NE(particle["message"].get<std::string>().find("contact.stiffness_particle 1e+07"),
            std::string::npos) << particle["message"];
  EXPECT_NE(r["warnings"][1]["message"].get<std::string>().find("contact.stiffness_wall"),
            std::string::npos);
  EXPECT_NE(o.err.find("warning: stiffness_material: contact.stiffness_particle"), std::string::npos)
      << o.err;
  const Outcome strict = granudamp("run " + lead + " --strict --out " + (dir_ / "strict").string());
  EXPECT_EQ(strict.exitCode, 1);
  EXPECT_TRUE(fs::exists(dir_ / "strict" / "result.json"));

  const Outcome soft = granudamp("run " + std::string(GRANUDAMP_CASES) +
                                 "/table1.json --set time.settle=0.1 --set time.duration=0.4"
                                 " --set contact.stiffness_particle=2e5 --set contact.stiffness_wall=2e5"
                                 " --out " + (dir_ / "soft").string());
  ASSERT_EQ(soft.exitCode, 0) << soft.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(dir_ / "soft" / "result.json"));
  ASSERT_FALSE(s["warnings"].empty());
  EXPECT_EQ(s["warnings"][0]["code"], "hertz_overlap");
  EXPECT_EQ(s["warnings"][0]["value"], s["max_overlap_ratio"]);
  EXPECT_GT(s["max_overlap_ratio"].get<double>(), 0.05);
  EXPECT_EQ(s["warnings"][0]["limit"], 0.05);

  // The materials' own stiffness (no key given), a resolved step: nothing to say.
  const Outcome plain = granudamp("run " + quickCase() +
                                  " --set contact.stiffness_particle=null --set contact.stiffness_wall=null"
                                  " --strict --out " + (dir_ / "plain").string());
  EXPECT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "plain" / "result.json"))["warnings"],
            nlohmann::json::array());
}

// The step is chosen at time.impact_speed before the run; impacts much faster than that
// guess have fewer steps than the rule's 10, and the warning gives the speed they had.
TEST_F(RunVerb, ImpactsFasterThanTheGuessAreNamed) {
  const Outcome o = granudamp("run " + quickCase() +
                              " --set time.impact_speed=1e-5 --set time.step=auto --out " +
                              (dir_ / "run").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json r = nlohmann::json::parse(slurp(dir_ / "run" / "result.json"));
  const nlohmann::json* steps = nullptr;
  for (const nlohmann::json& w : r["warnings"]) {
    if (w["code"] == "steps_per_contact") steps = &w;
  }
  ASSERT_NE(steps, nullptr) << r["warnings"].dump();
  EXPECT_LT((*steps)["value"].get<double>(), 10.0);
  EXPECT_EQ((*steps)["limit"], 10.0);
  EXPECT_NE((*steps)["message"].get<std::string>().find("time.impact_speed assumed 1e-05 m/s"),
            std::string::npos) << (*steps)["message"];
  // At Table 1's own step the same impacts have their steps: no such warning.
  const Outcome fine = granudamp("run " + quickCase() + " --set time.impact_speed=1e-5 --out " +
                                 (dir_ / "fine").string());
  ASSERT_EQ(fine.exitCode, 0) << fine.err;
  for (const nlohmann::json& w : nlohmann::json::parse(slurp(dir_ / "fine" / "result.json"))["warnings"]) {
    EXPECT_NE(w["code"], "steps_per_contact");
  }
}

// A run that crosses a limit stops with exit 1 and a diagnosis, and writes no result.
TEST_F(RunVerb, UnstableRunStopsWithDiagnosis) {
  const Outcome o = granudamp("run " + quickCase() + " --set limits.max_overlap_ratio=0.001" +
                              " --out " + (dir_ / "run").string());
  EXPECT_EQ(o.exitCode, 1);
  EXPECT_NE(o.err.find("unstable simulation: overlap / radius = "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("at contact "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(", contact forces'"), std::string::npos) << o.err;  // phase and stage
  EXPECT_NE(o.err.find("so the contacts are too soft for it"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "result.json"));
}

TEST_F(RunVerb, RunRecordsATrajectoryAndRendersIt) {
  const fs::path out = dir_ / "run";
  const Outcome o = granudamp("run " + quickCase() + " --set output.render.enabled=true" +
                              " --set output.render.width=160 --set output.render.height=90" +
                              " --set output.trajectory.frames_per_period=8 --out " + out.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  // 2 periods x 8 frames: the trajectory's frames and the PNGs, each 160 x 90, 45 degrees of
  // the excitation apart; the contact sheet the last period's eight frames in time order, in
  // tiles half the frames' width.
  const nlohmann::json trajectory = nlohmann::json::parse(slurp(out / "trajectory.json"));
  EXPECT_EQ(trajectory["frames"].size(), 16u);
  const nlohmann::json index = nlohmann::json::parse(slurp(out / "frames" / "frames.json"));
  ASSERT_EQ(index["frames"].size(), 16u);
  for (std::size_t k = 0; k < 16; ++k) {
    const nlohmann::json& frame = index["frames"][k];
    EXPECT_EQ(pngSize(out / "frames" / frame["file"].get<std::string>()), (PngSize{160, 90})) << k;
    if (k > 0) {
      const double step = frame["phase_degrees"].get<double>() -
                          index["frames"][k - 1]["phase_degrees"].get<double>();
      EXPECT_NEAR(std::fmod(step + 360.0, 360.0), 45.0, 0.01) << k;  // a step is 0.008 degrees
    }
  }
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_0016.png"));
  const nlohmann::json& sheet = index["contact_sheet"];
  EXPECT_EQ(pngSize(out / "frames" / "contact_sheet.png"),
            (PngSize{sheet["width"].get<std::uint32_t>(), sheet["height"].get<std::uint32_t>()}));
  ASSERT_EQ(sheet["tiles"].size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    const nlohmann::json& tile = sheet["tiles"][k];
    EXPECT_EQ(tile["frame"], 8 + k);
    EXPECT_EQ(tile["scene"][2].get<float>() - tile["scene"][0].get<float>(), 80.0f);
  }
  // Rendering again, into another folder, with other settings: their size, and a VTK series
  // of both parts at every frame with the run's 20 spheres.
  const fs::path top = dir_ / "top";
  const Outcome again = granudamp("render " + out.string() + " --out " + top.string() +
                                  " --view top --colour contact --width 200 --height 100 --vtk");
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(pngSize(top / "frame_0015.png"), (PngSize{200, 100}));
  const std::string series = slurp(top / "vtk" / "trajectory.pvd");
  int dataSets = 0;
  for (std::size_t at = 0; (at = series.find("<DataSet ", at)) != std::string::npos; ++at) {
    ++dataSets;
  }
  EXPECT_EQ(dataSets, 2 * 16);
  EXPECT_NE(slurp(top / "vtk" / "particles_0015.vtp").find("NumberOfPoints=\"20\""),
            std::string::npos);
}

}  // namespace

// The command line as a user meets it: exit codes, the exact error texts, and nothing
// written under --out on bad input. Runs the built executable.
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

#include "cli_fixture.hpp"

namespace {

using namespace granudamp_test;

// A short valid case: a few particles, a few periods.
std::string quickCase() {
  std::string arguments = GRANUDAMP_CASES;  // appended, not chained: GCC 12 warns on the chain
  arguments += "/table1.json --set particles.count=20";
  arguments += " --set time.settle=0.02 --set time.duration=0.2 --set time.window=0.1";
  return arguments;
}

TEST_F(Cli, RunWritesResultWithContractKeys) {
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

TEST_F(Cli, ValidatePrintsResolvedCaseThatValidatesAgain) {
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

TEST_F(Cli, SetMaterialMemberStartsFromTheDefaultMaterial) {
  const Outcome o = granudamp("validate " + write("empty.json", "{}") +
                              " --set particles.material.density=2000");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json m = nlohmann::json::parse(o.out)["particles"]["material"];
  EXPECT_EQ(m["density"], 2000);
  EXPECT_EQ(m["youngs_modulus"], 3.2e9);  // acrylic's
  EXPECT_EQ(m["poisson_ratio"], 0.35);
}

TEST_F(Cli, SetOverridesAndReplacesTheAlternative) {
  const std::string base = write("base.json", R"({"particles": {"count": 10}})");
  const Outcome o = granudamp("validate " + base +
                              " --set particles.mass_ratio=0.092 --set excitation.mode=prescribed");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json resolved = nlohmann::json::parse(o.out);
  EXPECT_FALSE(resolved["particles"].contains("count"));
  EXPECT_EQ(resolved["particles"]["mass_ratio"], 0.092);
  EXPECT_EQ(resolved["excitation"]["mode"], "prescribed");
}

struct BadCase {
  const char* name;
  const char* caseText;  // written to case.json
  const char* extraArgs;
  const char* expectedError;  // "FILE" stands for the case file's path
};

class BadInput : public Cli, public ::testing::WithParamInterface<BadCase> {};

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

TEST_F(Cli, ReportsEveryProblemAtOnce) {
  const std::string file =
      write("case.json", R"({"primary": {"mass": 0, "stifness": 3}, "gravity": "down"})");
  const Outcome o = granudamp("validate " + file);
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("/primary/mass: must be > 0, got 0"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/primary/stifness: unknown key"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/gravity: must be a number (m/s^2), got \"down\""), std::string::npos)
      << o.err;
}

TEST_F(Cli, UnwritableOutIsBadInput) {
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
TEST_F(Cli, ParticlesSinkingThroughTheFloorStopTheRunWithTheFloorNamed) {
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
TEST_F(Cli, RunOutOfItsDepthSaysSoAndStrictFails) {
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
TEST_F(Cli, ImpactsFasterThanTheGuessAreNamed) {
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

// A full disk, made by a file-size limit (`ulimit -f`, 512-byte blocks; granudamp ignores
// SIGXFSZ so the write fails instead of the process dying): a clear error naming the file,
// exit 1, nothing half-written under a name a reader would take for whole, and a rerun with
// the space back completes from what was kept.
TEST_F(Cli, FullDiskNamesTheFileLeavesNothingHalfWrittenAndARerunCompletes) {
  const std::string study = write("study.json", std::string(R"({ "kind": "frequency_response",
    "base": ")") + GRANUDAMP_CASES + R"(/table1.json",
    "set": { "particles.count": 20, "time.settle": 0.05, "output.checkpoint.interval": false },
    "x": { "key": "excitation.frequency", "values": [10.5, 11.5, 12.5] },
    "steady_state": { "max_time": 0.5, "starts": 1 } })");
  // (Checkpoints off: a full disk while checkpointing is tests/checkpoint_test.cpp's.)
  const auto limited = [this](int blocks, const std::string& args) {
    return granudamp(args, "", "ulimit -f " + std::to_string(blocks) + ";");
  };
  const auto names = [](const fs::path& dir, const std::string& extension) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == extension;
    return n;
  };
  // A point: its end state does not fit; no point file is left to promise it.
  const fs::path points = dir_ / "points-full";
  Outcome o = limited(1, "study " + study + " --jobs 1 --out " + points.string());
  EXPECT_EQ(o.exitCode, 1);
  EXPECT_NE(o.err.find(".state: cannot write the file: File too large"), std::string::npos) << o.err;
  EXPECT_EQ(names(points / "points", ".json"), 0);
  o = granudamp("study " + study + " --jobs 1 --out " + points.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.out.find("3 points (3 run, 0 cached)"), std::string::npos) << o.out;
  // The report: the points are kept, no report.json, and gnuplot's cut PNG is removed.
  const fs::path report = dir_ / "report-full";
  o = limited(8, "study " + study + " --jobs 1 --out " + report.string());
  EXPECT_EQ(o.exitCode, 1);
  EXPECT_NE(o.err.find("report.json: cannot write the file: File too large"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(report / "report.json"));
  EXPECT_FALSE(fs::exists(report / "study.png"));
  EXPECT_EQ(names(report / "points", ".json"), 3);
  o = granudamp("study " + study + " --jobs 1 --out " + report.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.out.find("3 points (0 run, 3 cached)"), std::string::npos) << o.out;
  // A run's time series: cut at its last whole row, and no result.json.
  const fs::path run = dir_ / "run-full";
  o = limited(4, "run " + quickCase() + " --out " + run.string());
  EXPECT_EQ(o.exitCode, 1);
  EXPECT_NE(o.err.find("timeseries.csv: write failed: "), std::string::npos) << o.err;
  const std::string rows = slurp(run / "timeseries.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back(), '\n');
  EXPECT_LE(rows.size(), 4u * 512u);
  EXPECT_FALSE(fs::exists(run / "result.json"));
  // Frames: the one that does not fit is not left, whole or as its .part.
  const fs::path recorded = dir_ / "recorded";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true --out " +
                      recorded.string()).exitCode, 0);
  const fs::path frames = dir_ / "frames-full";
  o = limited(8, "render " + recorded.string() + " --out " + frames.string() + " --width 320 --height 180");
  EXPECT_EQ(o.exitCode, 1);
  EXPECT_NE(o.err.find("frame_0000.png: "), std::string::npos) << o.err;
  EXPECT_EQ(names(frames, ".png") + names(frames, ".part"), 0);
  EXPECT_FALSE(fs::exists(frames / "frames.json"));
  o = granudamp("render " + recorded.string() + " --out " + frames.string() + " --width 320 --height 180");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_TRUE(fs::exists(frames / "frames.json"));
}

// A run that crosses a limit stops with exit 1 and a diagnosis, and writes no result.
TEST_F(Cli, UnstableRunStopsWithDiagnosis) {
  const Outcome o = granudamp("run " + quickCase() + " --set limits.max_overlap_ratio=0.001" +
                              " --out " + (dir_ / "run").string());
  EXPECT_EQ(o.exitCode, 1);
  EXPECT_NE(o.err.find("unstable simulation: overlap / radius = "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("at contact "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(", contact forces'"), std::string::npos) << o.err;  // phase and stage
  EXPECT_NE(o.err.find("so the contacts are too soft for it"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "result.json"));
}

TEST_F(Cli, RunRecordsATrajectoryAndRendersIt) {
  const fs::path out = dir_ / "run";
  const Outcome o = granudamp("run " + quickCase() + " --set output.render.enabled=true" +
                              " --set output.render.width=160 --set output.render.height=90" +
                              " --set output.trajectory.frames_per_period=8 --out " + out.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  // 2 periods x 8 frames: the trajectory's frames and the PNGs, each 160 x 90, 45 degrees of
  // the excitation apart; the contact sheet two rows of four half-size tiles.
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
  EXPECT_EQ(pngSize(out / "frames" / "contact_sheet.png"), (PngSize{4 * 80, 2 * 45}));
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

// --video: flow.mp4 is H.264 in yuv420p with one video frame a frame at 24 a second (what
// ffprobe reads back), flow.webp an animated WebP; without ffmpeg on PATH the frames are
// still written and the error names the package (exit 1).
TEST_F(Cli, RenderVideoIsH264WithEveryFrameAndAMissingFfmpegNamesThePackage) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true" +
                      " --set output.trajectory.frames_per_period=8 --out " + out.string()).exitCode, 0);
  const fs::path frames = dir_ / "frames";
  const Outcome o = granudamp("render " + out.string() + " --out " + frames.string() +
                              " --width 161 --height 91 --video");  // odd sides: padded
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.out.find("MB a second of video"), std::string::npos) << o.out;
  const std::string probe = (dir_ / "probe.txt").string();
  ASSERT_EQ(std::system(("ffprobe -v error -count_frames -show_entries "
                         "stream=codec_name,pix_fmt,width,height,nb_read_frames,r_frame_rate "
                         "-of default=noprint_wrappers=1 " + (frames / "flow.mp4").string() +
                         " >" + probe).c_str()), 0);
  const std::string streams = slurp(probe);
  for (const char* line : {"codec_name=h264", "pix_fmt=yuv420p", "width=162", "height=92",
                           "r_frame_rate=24/1", "nb_read_frames=16"}) {
    EXPECT_NE(streams.find(line), std::string::npos) << line << " in " << streams;
  }
  const std::string webp = slurp(frames / "flow.webp");
  ASSERT_GT(webp.size(), 30u);
  EXPECT_EQ(webp.substr(0, 4), "RIFF");
  EXPECT_EQ(webp.substr(8, 4), "WEBP");
  EXPECT_NE(webp.find("ANIM"), std::string::npos);  // animated, not a still
  const nlohmann::json index = nlohmann::json::parse(slurp(frames / "frames.json"));
  EXPECT_EQ(index["video"]["file"], "flow.mp4");
  EXPECT_EQ(index["video"]["bytes"].get<long>(), static_cast<long>(fs::file_size(frames / "flow.mp4")));

  const fs::path bare = dir_ / "no-ffmpeg";
  const Outcome missing = granudamp("render " + out.string() + " --out " + bare.string() +
                                    " --width 64 --height 36 --video", "PATH=/nonexistent");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("no video: ffmpeg not found: install ffmpeg"), std::string::npos)
      << missing.err;
  EXPECT_TRUE(fs::exists(bare / "frame_0015.png"));
  EXPECT_TRUE(fs::exists(bare / "contact_sheet.png"));
  EXPECT_TRUE(fs::exists(bare / "frames.json"));
  for (const char* name : {"flow.mp4", "flow.webp", "flow.mp4.part", "flow.ffmpeg.log"}) {
    EXPECT_FALSE(fs::exists(bare / name)) << name;
  }
}

// When no OpenGL context can be had, rendering stops with the reason (exit 1). The failure
// is provoked by naming a backend this build lacks; OSMesa itself is not made to fail.
TEST_F(Cli, ContextFailureIsAClearError) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true --out " +
                      out.string()).exitCode, 0);
  const Outcome o = granudamp("render " + out.string() + " --out " + (dir_ / "f").string() +
                              " --width 64 --height 36");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  ::setenv("GRANUDAMP_GL_BACKEND", "none", 1);
  const Outcome failed = granudamp("render " + out.string() + " --out " + (dir_ / "g").string());
  ::unsetenv("GRANUDAMP_GL_BACKEND");
  EXPECT_EQ(failed.exitCode, 1);
  EXPECT_NE(failed.err.find("rendering failed: GRANUDAMP_GL_BACKEND=none: no such OpenGL "
                            "backend in this build (available: osmesa)"),
            std::string::npos) << failed.err;
}

TEST_F(Cli, TrajectoryOptionsThatRecordNothingAreRefused) {
  const Outcome o = granudamp("validate " + quickCase() + " --set output.trajectory.enabled=true" +
                              " --set output.trajectory.interval=1");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("/output/trajectory/interval: frames are 1 s apart, longer than the "
                       "recorded span"), std::string::npos) << o.err;
}

TEST_F(Cli, RenderRefusesAMissingTrajectoryAndWritesNothing) {
  const Outcome o = granudamp("render " + dir_.string() + " --out " + (dir_ / "frames").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("trajectory.json: no trajectory here"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
  const Outcome badView = granudamp("render " + dir_.string() + " --out x --view sideways");
  EXPECT_EQ(badView.exitCode, 2);
  // Refused for the view (before the trajectory is looked for), naming the choices.
  EXPECT_NE(badView.err.find("--view: sideways not in {perspective,side,top}"), std::string::npos)
      << badView.err;
  EXPECT_EQ(badView.err.find("no trajectory"), std::string::npos) << badView.err;
  // With a trajectory present, an unwritable --out is bad input too.
  const fs::path run = dir_ / "run";
  ASSERT_EQ(granudamp("run " + quickCase() + " --set output.trajectory.enabled=true --out " +
                      run.string()).exitCode, 0);
  // A truncated binary is refused before anything is written.
  fs::copy(run, dir_ / "cut", fs::copy_options::recursive);
  fs::resize_file(dir_ / "cut" / "trajectory.bin", 100);
  const Outcome cut = granudamp("render " + (dir_ / "cut").string() + " --out " +
                                (dir_ / "cut-frames").string());
  EXPECT_EQ(cut.exitCode, 2);
  EXPECT_NE(cut.err.find("trajectory.bin: 100 bytes, but the index describes"), std::string::npos)
      << cut.err;
  EXPECT_FALSE(fs::exists(dir_ / "cut-frames"));
  const Outcome unwritable = granudamp("render " + run.string() + " --out /proc/granudamp-frames");
  EXPECT_EQ(unwritable.exitCode, 2);
  EXPECT_NE(unwritable.err.find("--out /proc/granudamp-frames: cannot create the directory"),
            std::string::npos) << unwritable.err;
}

TEST_F(Cli, MissingFileAndBadCommandLine) {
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

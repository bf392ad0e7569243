// `granudamp run` refusing the drives' bad keys and a structure's bad modes: exit 2, the
// loader's exact message naming the file, the key and the reason, nothing written under --out.
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

using namespace granudamp_test;

struct BadDrive {
  const char* name;
  const char* settings;  // --set arguments on the Table-1 case
  const char* expectedError;  // after "FILE: "
};

class DriveInput : public CliTest, public ::testing::WithParamInterface<BadDrive> {};

TEST_P(DriveInput, ExitsTwoWithTheExactMessageAndWritesNothing) {
  const BadDrive& c = GetParam();
  const std::string file = std::string(GRANUDAMP_CASES) + "/table1.json";
  const fs::path out = dir_ / "out";
  const Outcome o = granudamp("run " + file + " --out " + out.string() + " " + c.settings);
  EXPECT_EQ(o.exitCode, 2);
  const std::string expected = file + ": " + c.expectedError;
  EXPECT_NE(o.err.find(expected), std::string::npos) << "stderr was:\n" << o.err;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Messages, DriveInput,
    ::testing::Values(
        BadDrive{"BandAboveTheSeriesNyquist",
                 "--set excitation.signal=random --set excitation.random.acceleration_psd=1"
                 " --set excitation.random.f_low=5 --set excitation.random.f_high=600"
                 " --set output.timeseries.interval=0.001",
                 "/excitation/random/f_high: must be at most the time series' Nyquist frequency "
                 "500 Hz (output.timeseries.interval 0.001 s), got 600"},
        BadDrive{"BandBelowTheResolution",
                 "--set excitation.signal=random --set excitation.random.acceleration_psd=1"
                 " --set excitation.random.f_low=5 --set excitation.random.f_high=30"
                 " --set excitation.random.segment=0.1",
                 "/excitation/random/f_low: must be at least the spectra's resolution 1 / "
                 "excitation.random.segment = 10 Hz, got 5"},
        BadDrive{"NegativePsd",
                 "--set excitation.signal=random --set excitation.random.acceleration_psd=-1"
                 " --set excitation.random.f_low=5 --set excitation.random.f_high=30",
                 "/excitation/random/acceleration_psd: must be >= 0, got -1"},
        BadDrive{"FreeDecayWithoutADisplacement", "--set excitation.mode=free",
                 "/primary/initial_displacement: required by a free decay (excitation.mode "
                 "free): released from rest at its equilibrium, the primary would not move"},
        BadDrive{"ForceAmplitudeOnABaseDrive", "--set excitation.force_amplitude=1",
                 "/excitation/force_amplitude: is the amplitude of a force drive (N); this is a "
                 "base drive (excitation.mode)"},
        BadDrive{"BaseAmplitudeOnAForceDrive",
                 "--set excitation.mode=force --set excitation.force_amplitude=1"
                 " --set excitation.amplitude=0.001",
                 "/excitation/amplitude: is a length (m), the amplitude of a base or prescribed "
                 "motion; a force drive's amplitude is excitation.force_amplitude (N)"},
        // 380 spheres the placement lattice holds (393 at most), packed loosely to 0.0355 m
        // under the 38 mm ceiling: less than a diameter of room.
        BadDrive{"VerticalBedWithoutRoom",
                 "--set excitation.direction=vertical --set particles.count=380",
                 "/cavity/height: a vertical drive needs the bed to settle with a particle's "
                 "diameter of room under the ceiling: 380 particles pack to about 0.0354537 m, the cavity is 0.038 m high"},
        BadDrive{"RandomKeyOnAHarmonicDrive", "--set excitation.random.f_low=5",
                 "/excitation/random/f_low: belongs to a random drive; excitation.signal is "
                 "harmonic"}),
    [](const ::testing::TestParamInfo<BadDrive>& param) { return std::string(param.param.name); });

struct BadModes {
  const char* name;
  void (*edit)(nlohmann::json& primary);  // on the cantilever case's primary
  const char* expectedError;              // after "FILE: "
};

class ModesInput : public CliTest, public ::testing::WithParamInterface<BadModes> {};

TEST_P(ModesInput, ExitsTwoWithTheExactMessageAndWritesNothing) {
  const BadModes& c = GetParam();
  nlohmann::json document =
      nlohmann::json::parse(slurp(std::string(GRANUDAMP_CASES) + "/cantilever_two_modes.json"));
  c.edit(document["primary"]);
  const fs::path file = dir_ / "modes.json";
  std::ofstream(file) << document.dump();
  const fs::path out = dir_ / "out";
  const Outcome o = granudamp("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(o.exitCode, 2);
  const std::string expected = file.string() + ": " + c.expectedError;
  EXPECT_NE(o.err.find(expected), std::string::npos) << "stderr was:\n" << o.err;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Messages, ModesInput,
    ::testing::Values(
        BadModes{"ModesBesideTheFirstModesKeys", [](nlohmann::json& p) { p["mass"] = 0.3; },
                 "/primary/mass: is the first mode's, which primary.modes gives: give one or "
                 "the other"},
        BadModes{"ModeWithoutMass", [](nlohmann::json& p) { p["modes"][1].erase("mass"); },
                 "/primary/modes/1/mass: missing: a mode needs a modal mass > 0 (kg)"},
        BadModes{"ModeOfZeroMass", [](nlohmann::json& p) { p["modes"][0]["mass"] = 0; },
                 "/primary/modes/0/mass: must be a modal mass > 0 (kg), got 0"},
        BadModes{"NegativeStiffness", [](nlohmann::json& p) { p["modes"][1]["stiffness"] = -1; },
                 "/primary/modes/1/stiffness: must be a modal stiffness > 0 (N/m), got -1"},
        BadModes{"CavityAtANodeOfEveryMode",
                 [](nlohmann::json& p) {
                   for (nlohmann::json& m : p["modes"]) m["shape"] = 0;
                 },
                 "/primary/modes: every mode's shape is 0: the cavity is at a node of every "
                 "mode"},
        BadModes{"DampingAndDampingRatio",
                 [](nlohmann::json& p) { p["modes"][0]["damping"] = 0.1; },
                 "/primary/modes/0: give either damping or damping_ratio, not both"},
        BadModes{"MoreThanSixModes",
                 [](nlohmann::json& p) {
                   while (p["modes"].size() < 7) p["modes"].push_back(p["modes"][0]);
                 },
                 "/primary/modes: must be a list of 1 to 6 modes, got"}),
    [](const ::testing::TestParamInfo<BadModes>& param) { return std::string(param.param.name); });

// A free decay releases one primary: several modes are refused.
TEST_F(CliTest, AFreeDecayOfSeveralModesIsRefused) {
  const std::string file = std::string(GRANUDAMP_CASES) + "/cantilever_two_modes.json";
  const fs::path out = dir_ / "out";
  const Outcome o =
      granudamp("run " + file + " --out " + out.string() +
                " --set excitation.mode=free --set primary.initial_displacement=0.01");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find(file + ": /primary/modes: has 2 modes: a free decay of several modes is "
                              "not supported (a free decay releases one primary)"),
            std::string::npos)
      << "stderr was:\n" << o.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

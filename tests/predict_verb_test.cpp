// `granudamp predict`: a small characterization (20 spheres, 8-9 Hz, Gamma 0.5-2) predicts a
// structure study inside its range and writes a study's report; outside its range, from a
// folder that is no characterization, or for a study that is no frequency response it says
// why, exits 2 and writes nothing.
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

using namespace granudamp_test;

class PredictVerb : public CliTest {
 protected:
  // The map, once per test (a few seconds).
  std::string characterize() {
    const std::string study = write("map.json", R"({
      "kind": "characterization",
      "base": ")" + std::string(GRANUDAMP_CASES) + R"(/table1.json",
      "set": {"particles.count": 20, "time.settle": 0.1},
      "x": {"key": "excitation.frequency", "values": [8.0, 9.0]},
      "accelerations": [0.5, 2.0],
      "steady_state": {"max_time": 1.0, "starts": 1}
    })");
    const std::string out = (dir_ / "map").string();
    const Outcome o = granudamp("study " + study + " --out " + out);
    EXPECT_EQ(o.exitCode, 0) << o.err;
    return out;
  }
  // A's base amplitude puts the cavity near Gamma 1-1.6 at 8-9 Hz.
  std::string structure(double amplitude) {
    return write("structure.json", R"({
      "kind": "frequency_response",
      "base": ")" + std::string(GRANUDAMP_CASES) + R"(/table1.json",
      "set": {"particles.count": 20, "excitation.amplitude": )" + std::to_string(amplitude) + R"(},
      "x": {"key": "excitation.frequency", "values": [8.0, 8.5, 9.0]},
      "curves": [{"label": "no damper", "set": {"particles.count": 0}}, {"label": "damper"}]
    })");
  }
};

TEST_F(PredictVerb, PredictsInsideTheMapAndRefusesOutsideIt) {
  const std::string map = characterize();
  const fs::path out = dir_ / "predicted";
  Outcome o = granudamp("predict " + map + " " + structure(0.002) + " --out " + out.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["kind"], "prediction");
  EXPECT_EQ(report["points"].size(), 6u);
  EXPECT_EQ(report["curves"].size(), 2u);
  for (const auto& p : report["points"]) {
    EXPECT_GT(p["rms_displacement"].get<double>(), 0.0);
    EXPECT_LE(p["rms_ci_low"].get<double>(), p["rms_displacement"].get<double>());
  }
  EXPECT_TRUE(fs::exists(out / "structure.png"));

  const fs::path outside = dir_ / "outside";
  o = granudamp("predict " + map + " " + structure(1e-4) + " --out " + outside.string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("the prediction would extrapolate the map"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("below the map's smallest Gamma 0.5"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(outside));

  const std::string sweep = write("sweep.json", R"({
      "kind": "sweep", "base": ")" + std::string(GRANUDAMP_CASES) + R"(/table1.json",
      "x": {"key": "excitation.amplitude", "values": [0.001, 0.002]}})");
  o = granudamp("predict " + map + " " + sweep + " --out " + outside.string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("a prediction is of a frequency_response study, not a sweep"),
            std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(outside));
}

TEST_F(PredictVerb, RefusesAFolderThatIsNoCharacterization) {
  const fs::path out = dir_ / "predicted";
  const Outcome o = granudamp("predict " + dir_.string() + " " + structure(0.002) + " --out " +
                              out.string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("give the --out folder of a characterization study"), std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

// `granudamp bench --quick` end to end: both ladders, bench.json's table, the plots, reuse of
// finished runs, and refused input. The ladder's numbers are not judged here (quick runs are
// too short to mean anything); judgeLadder's arithmetic is tested in unit_study.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "plot_script.hpp"

namespace granudamp_test {
namespace {

using nlohmann::json;

// A ladder's plot: a 960 x 640 PNG, and beside it the gnuplot script whose inline data put
// each rung at (its time, its error in percent; errors below 0.05% at 0.05%) with the
// error's interval as its bar (its ends likewise).
void expectPlotOfRungs(const fs::path& png, const json& rungs) {
  EXPECT_EQ(pngSize(png), (PngSize{960, 640})) << png;
  const PlotScript script = readPlotScript(slurp(fs::path(png).replace_extension(".gp")));
  const auto percent = [](double error) { return 100.0 * std::max(error, 5e-4); };
  const auto same = [](double drawn, double data) { return std::abs(drawn - data) <= 1e-9 * data; };
  for (const json& rung : rungs) {
    const double seconds = rung["seconds"].get<double>(), error = rung["error"].get<double>();
    const double uncertainty = rung["uncertainty"].get<double>();
    const ScriptRow* drawn = nullptr;  // in a series with bars (the Pareto front's line has none)
    for (const ScriptSeries& s : script.series) {
      for (const ScriptRow& r : s.rows) {
        if (s.bars && same(r.x, seconds) && same(r.y, percent(error))) drawn = &r;
      }
    }
    ASSERT_NE(drawn, nullptr) << png << ": " << rung["label"] << " at " << seconds << " s, "
                              << percent(error) << " %";
    EXPECT_TRUE(same(drawn->low, percent(error - uncertainty))) << png << ": " << rung["label"];
    EXPECT_TRUE(same(drawn->high, percent(error + uncertainty))) << png << ": " << rung["label"];
  }
}

TEST_F(BenchVerb, QuickBenchWritesBothLaddersAndPlots) {
  const Outcome r = granudamp("bench --quick --jobs 2 --out " + (dir_ / "b").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json bench = json::parse(slurp(dir_ / "b" / "bench.json"));
  for (const char* ladder : {"scene", "response"}) {
    const json& l = bench[ladder];
    ASSERT_GE(l["rungs"].size(), 8u) << ladder;
    const json& reference = l["rungs"][0];
    EXPECT_TRUE(reference["reference"].get<bool>());
    EXPECT_EQ(reference["error"].get<double>(), 0.0);
    bool paper = false, preview = false, pareto = false;
    for (const json& rung : l["rungs"]) {
      EXPECT_FALSE(rung["failed"].get<bool>()) << rung["label"];
      ASSERT_EQ(rung["samples"].size(), 2u);
      // A rung's time is its samples' mean; a scene rung's value too, and its error is that
      // value's distance from the reference's, relative.
      const json& samples = rung["samples"];
      const double seconds = rung["seconds"].get<double>();
      EXPECT_GT(seconds, 0.0);
      EXPECT_NEAR(seconds,
                  0.5 * (samples[0]["seconds"].get<double>() + samples[1]["seconds"].get<double>()),
                  1e-12 * seconds) << rung["label"];
      EXPECT_GT(rung["particle_steps_per_second"].get<double>(), 0.0);
      if (std::string(ladder) == "scene") {
        const double rms = rung["rms_displacement"].get<double>();
        // Seeds pooled as r.m.s. values: the root of the mean of their squares.
        const double a = samples[0]["rms_displacement"].get<double>();
        const double b = samples[1]["rms_displacement"].get<double>();
        EXPECT_NEAR(rms, std::sqrt(0.5 * (a * a + b * b)), 1e-15) << rung["label"];
        const double ref = reference["rms_displacement"].get<double>();
        EXPECT_NEAR(rung["error"].get<double>(), std::abs(rms - ref) / ref, 1e-12) << rung["label"];
      } else {
        EXPECT_GE(rung["error"].get<double>(), 0.0);
      }
      paper = paper || rung["preset"] == "paper";
      preview = preview || rung["preset"] == "preview";
      pareto = pareto || rung["pareto"].get<bool>();
    }
    EXPECT_TRUE(paper && preview && pareto) << ladder;
    expectPlotOfRungs(dir_ / "b" / l["png"].get<std::string>(), l["rungs"]);
  }
  EXPECT_NE(r.out.find("cheapest within 5%"), std::string::npos);
  // A rerun reuses every run: the same values and errors. (Times may differ where two rungs
  // share a point, the first of a sweep: both ran it, and the cache keeps one of the times.)
  const Outcome again = granudamp("bench --quick --jobs 2 --out " + (dir_ / "b").string());
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find(", 0 runs or points simulated"), std::string::npos) << again.out;
  const json second = json::parse(slurp(dir_ / "b" / "bench.json"));
  for (const char* ladder : {"scene", "response"}) {
    ASSERT_EQ(second[ladder]["rungs"].size(), bench[ladder]["rungs"].size());
    for (std::size_t k = 0; k < bench[ladder]["rungs"].size(); ++k) {
      const json& a = bench[ladder]["rungs"][k];
      const json& b = second[ladder]["rungs"][k];
      EXPECT_EQ(a["label"], b["label"]);
      EXPECT_EQ(a["rms_displacement"], b["rms_displacement"]) << a["label"];
      EXPECT_EQ(a["error"], b["error"]) << a["label"];
    }
  }
}

TEST_F(BenchVerb, BenchRefusesBadInputAndWritesNothing) {
  const std::string out = (dir_ / "b").string();
  Outcome r = granudamp("bench --quick --out " + out + " --set contact.frictoin=0.3");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("contact.frictoin"), std::string::npos) << r.err;
  r = granudamp("bench --quick --out " + out + " --set fidelity=paper");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("fidelity"), std::string::npos) << r.err;
  r = granudamp("bench --quick --out " + out + " --scene " + (dir_ / "missing.json").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace granudamp_test

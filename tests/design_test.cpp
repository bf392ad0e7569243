// `granudamp design` as a user meets it: design.json's contract keys, a fixed variable,
// resuming after a kill, and bad design files refused before anything is written.
#include <nlohmann/json.hpp>

#include "study_fixture.hpp"

namespace {

using namespace granudamp_test;
using nlohmann::json;

// A design of a small bed's cavity length: 20 spheres, three coarse frequencies, short
// steady states (about a second in all); `extra` adds or replaces top-level keys.
std::string smallDesign(const std::string& extra = "") {
  return std::string(R"({
  "kind": "design",
  "base": ")") + GRANUDAMP_CASES + R"(/table1.json",
  "set": { "particles.count": 20, "time.settle": 0.05 },
  "frequency": { "from": 11.0, "to": 12.0, "step": 0.5, "tolerance": 0.5 },
  "steady_state": { "max_time": 0.5, "starts": 1 },
  "variables": { "cavity.length": { "from": 0.03, "to": 0.09 },
                 "particles.radius": { "levels": [0.003, 0.0035] } },
  "budget": { "points": 15 },
  "search": { "initial_designs": 4, "stop_fraction": 1e-6 })" +
         extra + "\n}\n";
}

// design.json without what depends on the machine's speed.
json comparableDesign(json d) {
  d.erase("wall_seconds");
  d.erase("core_seconds");
  d["budget"].erase("core_seconds_used");
  for (json& e : d["evaluations"]) e.erase("core_seconds");
  d["best"].erase("core_seconds");
  return d;
}

TEST_F(DesignVerb, DesignWritesItsEvaluationsAndTheBestWithItsInterval) {
  const std::string design = write("design.json", smallDesign());
  const Outcome o = granudamp("design " + design + " --out " + (dir_ / "out").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json d = readJson(dir_ / "out" / "design.json");
  ASSERT_GE(d["evaluations"].size(), 4u);
  for (const json& e : d["evaluations"]) {
    for (const char* key : {"cavity.length", "particles.radius", "objective", "objective_ci_low",
                            "objective_ci_high", "peak_frequency", "points"}) {
      EXPECT_TRUE(e.contains(key)) << key;
    }
    EXPECT_LE(e["objective_ci_low"].get<double>(), e["objective"].get<double>());
    EXPECT_GE(e["objective_ci_high"].get<double>(), e["objective"].get<double>());
    EXPECT_GE(e["cavity.length"].get<double>(), 0.03);
    EXPECT_LE(e["cavity.length"].get<double>(), 0.09);
  }
  // No design twice: a repeat would only read the first one's points back from the cache.
  for (std::size_t i = 0; i < d["evaluations"].size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(d["evaluations"][i]["cavity.length"] == d["evaluations"][j]["cavity.length"] &&
                   d["evaluations"][i]["particles.radius"] == d["evaluations"][j]["particles.radius"])
          << i << " repeats " << j;
    }
  }
  // The budget: no design of the mean cost so far fits in what is left.
  const int used = d["budget"]["points_used"].get<int>();
  EXPECT_LE(used, 15 + 2);  // a design may cost more than the mean (its refinement)
  const auto designs = static_cast<int>(d["evaluations"].size());
  EXPECT_GT(used + (used + designs - 1) / designs, 15);
  EXPECT_EQ(d["points_simulated"], d["budget"]["points_used"]);
  EXPECT_EQ(d["runs_simulated"], d["points_simulated"]);  // one start a point here, none cached
  const json& best = d["best"];
  for (const char* key : {"cavity.length", "particles.radius", "objective", "objective_ci_low",
                          "objective_ci_high", "surrogate_mean", "surrogate_sd"}) {
    EXPECT_TRUE(best.contains(key)) << key;
  }
  // The best is one of the evaluations, and the surrogate runs along each variable.
  bool found = false;
  for (const json& e : d["evaluations"]) found |= e["cavity.length"] == best["cavity.length"];
  EXPECT_TRUE(found);
  EXPECT_EQ(d["surrogate"]["cavity.length"]["x"].size(), 41u);
  EXPECT_EQ(d["surrogate"]["particles.radius"]["x"], json::parse("[0.003, 0.0035]"));
  // The page: the response of the best and the runners-up, the objective along the length.
  const std::string page = slurp(dir_ / "out" / "index.html");
  EXPECT_NE(page.find("response.png"), std::string::npos);
  EXPECT_NE(page.find("objective_length.png"), std::string::npos);
  EXPECT_EQ(pngSize(dir_ / "out" / "response.png"), (PngSize{960, 640}));
  EXPECT_EQ(pngSize(dir_ / "out" / "objective_length.png"), (PngSize{960, 640}));
  EXPECT_NE(page.find("equivalent viscous damping"), std::string::npos);
  EXPECT_GT(best["equivalent_damping_ratio"].get<double>(), 0.0);
  const json& range = best["within_3_percent"]["cavity.length"];
  EXPECT_LE(range[0].get<double>(), best["cavity.length"].get<double>() + 0.0015);
  EXPECT_GE(range[1].get<double>(), best["cavity.length"].get<double>() - 0.0015);
}

TEST_F(DesignVerb, SetOnADesignVariableFixesIt) {
  const std::string design = write("design.json", smallDesign());
  const Outcome o = granudamp("design " + design + " --set particles.radius=0.0035 --set budget.points=6 --out " +
                              (dir_ / "fixed").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json d = readJson(dir_ / "fixed" / "design.json");
  EXPECT_EQ(d["fixed"]["particles.radius"], 0.0035);
  ASSERT_EQ(d["variables"].size(), 1u);
  for (const json& e : d["evaluations"]) EXPECT_EQ(e["particles.radius"], 0.0035);
}

// A time budget: the first design always runs; the next only when one of the mean cost so
// far fits, which none does in a millisecond. The time is the runs' own, summed.
TEST_F(DesignVerb, CoreSecondsBudgetStopsTheSearchWhenTheNextDesignWouldNotFit) {
  const std::string design = write("design.json", smallDesign(R"(, "budget": { "core_seconds": 0.001 })"));
  const Outcome o = granudamp("design " + design + " --out " + (dir_ / "timed").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json d = readJson(dir_ / "timed" / "design.json");
  ASSERT_EQ(d["evaluations"].size(), 1u);
  EXPECT_EQ(d["stopped"], "budget spent");
  EXPECT_TRUE(d["budget"]["points"].is_null());
  EXPECT_EQ(d["budget"]["core_seconds"], 0.001);
  const double used = d["budget"]["core_seconds_used"].get<double>();
  EXPECT_GT(used, 0.0);
  EXPECT_EQ(used, d["evaluations"][0]["core_seconds"].get<double>());
  EXPECT_EQ(used, d["core_seconds"].get<double>());
  // Each run is timed: a point of this bed takes a measurable time, and at most the search's.
  EXPECT_LE(used, 2.0 * d["wall_seconds"].get<double>());
}

// The r.m.s. over the band: each design is the band's three points (no peak search), its
// frequency the largest point's, and no equivalent damping (a peak's measure).
TEST_F(DesignVerb, BandRmsObjectiveRunsTheBandsPointsOnly) {
  const std::string design = write("design.json", smallDesign(R"(, "objective": "band_rms")"));
  const Outcome o = granudamp("design " + design + " --set budget.points=9 --out " + (dir_ / "band").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json d = readJson(dir_ / "band" / "design.json");
  EXPECT_EQ(d["objective"], "band_rms");
  ASSERT_EQ(d["evaluations"].size(), 3u);
  for (const json& e : d["evaluations"]) {
    EXPECT_EQ(e["points"], 3);
    EXPECT_LT(e["objective_ci_low"].get<double>(), e["objective"].get<double>());
    const double f = e["peak_frequency"].get<double>();
    EXPECT_TRUE(f == 11.0 || f == 11.5 || f == 12.0) << f;
  }
  EXPECT_FALSE(d["best"].contains("equivalent_damping_ratio"));
  EXPECT_NE(slurp(dir_ / "band" / "index.html").find("r.m.s. over the band"), std::string::npos);
}

TEST_F(DesignVerb, KilledDesignResumesAndEndsAsAnUninterruptedOne) {
  const std::string design = write("design.json", smallDesign());
  const std::string out = (dir_ / "resumed").string();
  const Outcome killed =
      granudamp("design " + design + " --out " + out, "GRANUDAMP_TEST_STOP_AFTER_RUNS=7");
  EXPECT_EQ(killed.exitCode, 3);
  // What finished is kept: the designs before the kill in design.json, their points cached.
  const json partial = readJson(fs::path(out) / "design.json");
  EXPECT_EQ(partial["evaluations"].size(), 2u);
  const Outcome resumed = granudamp("design " + design + " --out " + out);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const Outcome whole = granudamp("design " + design + " --out " + (dir_ / "whole").string());
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  json a = readJson(fs::path(out) / "design.json");
  json b = readJson(dir_ / "whole" / "design.json");
  EXPECT_EQ(a["runs_reused"], 7);
  EXPECT_EQ(a["runs_simulated"].get<int>() + 7, b["runs_simulated"].get<int>());
  for (json* d : {&a, &b}) {
    d->erase("runs_simulated");
    d->erase("runs_reused");
    for (json& e : (*d)["evaluations"]) e.erase("runs_reused");
    (*d)["best"].erase("runs_reused");
  }
  EXPECT_EQ(comparableDesign(a), comparableDesign(b));
}

TEST_F(DesignVerb, BadDesignFilesAreRefusedWithNothingWritten) {
  struct Bad {
    const char* name;
    std::string extra;
    const char* message;
  };
  const Bad cases[] = {
      {"unknown key", R"(, "colour": 1)", "/colour: unknown key"},
      {"empty range", R"(, "variables": { "cavity.length": { "from": 0.09, "to": 0.03 } })",
       "/variables/cavity.length: empty range"},
      {"not a design variable", R"(, "variables": { "primary.mass": { "from": 0.1, "to": 0.2 } })",
       "/variables/primary.mass: not a design variable"},
      {"budget of 0", R"(, "budget": { "points": 0 })", "/budget/points: must be an integer >= 1"},
      {"no budget", R"(, "budget": {})", "/budget: needs points"},
      {"unknown objective", R"(, "objective": "mean")", "/objective: must be \"peak\""},
      {"negative time", R"(, "budget": { "core_seconds": -5 })", "/budget/core_seconds: must be a number > 0"},
      {"constraint nobody meets",
       R"(, "variables": { "particles.mass_ratio": { "from": 0.1, "to": 0.2 } }, "constraints": { "max_mass_ratio": 0.05 })",
       "/constraints/max_mass_ratio: below the smallest particles.mass_ratio"},
      {"bad study key", R"(, "frequency": { "from": 11.0, "to": 12.0, "stepp": 0.5 })",
       "/frequency/stepp"},
      {"misspelt key", R"(, "budjet": { "points": 15 })",
       "/budjet: unknown key; did you mean 'budget'?"},
      {"misspelt variable", R"(, "variables": { "cavity.lenght": { "from": 0.03, "to": 0.09 } })",
       "/variables/cavity.lenght: not a design variable; did you mean 'cavity.length'?"},
      {"wrong type", R"(, "search": { "initial_designs": 2.5 })",
       "/search/initial_designs: must be an integer >= 2, got 2.5"},
  };
  for (const Bad& c : cases) {
    // A later key replaces the earlier one of the same name (the last one wins in JSON here).
    std::string text = smallDesign(c.extra);
    const std::string design = write("bad.json", text);
    const fs::path out = dir_ / "bad";
    const Outcome o = granudamp("design " + design + " --out " + out.string());
    EXPECT_EQ(o.exitCode, 2) << c.name;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << c.name << ": " << o.err;
    EXPECT_NE(o.err.find("bad.json"), std::string::npos) << c.name;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

}  // namespace

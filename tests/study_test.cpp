// `granudamp study` as a user meets it: the report's contract keys, results independent of
// the job count, resuming after a kill, and bad studies refused before anything runs.
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "study_fixture.hpp"

namespace {

using namespace granudamp_test;
using nlohmann::json;

TEST_F(StudyVerb, StudyWritesReportWithContractKeys) {
  const std::string study = write("study.json", smallStudy());
  const Outcome o = granudamp("study " + study + " --out " + (dir_ / "out").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(dir_ / "out" / "report.json");
  ASSERT_EQ(report["points"].size(), 3u);
  for (const json& p : report["points"]) {
    for (const char* key : {"excitation.frequency", "rms_displacement", "converged",
                            "wall_seconds", "excited_time", "key"}) {
      EXPECT_TRUE(p.contains(key)) << key;
    }
    EXPECT_GT(p["rms_displacement"].get<double>(), 0.0);
    EXPECT_EQ(p["particles_outside"], 0);
  }
  // Continuation: each point after the first starts from the one before.
  EXPECT_TRUE(report["points"][0]["continued_from"].is_null());
  EXPECT_EQ(report["points"][1]["continued_from"], report["points"][0]["key"]);
  ASSERT_EQ(report["curves"].size(), 1u);
  const json& curve = report["curves"][0];
  EXPECT_EQ(curve["x_key"], "excitation.frequency");
  EXPECT_EQ(curve["y_key"], "rms_displacement");
  EXPECT_EQ(curve["x"], json::parse("[10.5, 11.0, 11.5]"));
  EXPECT_EQ(curve["y"][1], report["points"][1]["rms_displacement"]);
  EXPECT_EQ(report["study"]["fidelity"], "preview");
  const std::string csv = slurp(dir_ / "out" / "points.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header and 3 points
  EXPECT_EQ(csv.rfind("curve,direction,role,excitation.frequency,rms_displacement", 0), 0u);
}

// Where the time went: each point's wall time split into settling, warm-up and measured
// blocks; the study's core-seconds into those and the rest; the progress log ends with it.
TEST_F(StudyVerb, StudyReportsWhereItsTimeWent) {
  const std::string study = write("study.json", smallStudy());
  const Outcome o = granudamp("study " + study + " --out " + (dir_ / "out").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(dir_ / "out" / "report.json");
  double settle = 0.0, warmup = 0.0, measured = 0.0;
  for (const json& p : report["points"]) {
    const double parts = p["settle_wall_seconds"].get<double>() +
                         p["warmup_wall_seconds"].get<double>() +
                         p["measured_wall_seconds"].get<double>();
    EXPECT_NEAR(parts, p["wall_seconds"].get<double>(), 1e-9);
    settle += p["settle_wall_seconds"].get<double>();
    warmup += p["warmup_wall_seconds"].get<double>();
    measured += p["measured_wall_seconds"].get<double>();
  }
  // Only the chain's first point settles; every point measures.
  EXPECT_GT(report["points"][0]["settle_wall_seconds"].get<double>(),
            report["points"][1]["settle_wall_seconds"].get<double>());
  const json& time = report["summary"]["time"];
  EXPECT_NEAR(time["settle_seconds"].get<double>(), settle, 1e-9);
  EXPECT_NEAR(time["warmup_seconds"].get<double>(), warmup, 1e-9);
  EXPECT_NEAR(time["measured_seconds"].get<double>(), measured, 1e-9);
  EXPECT_GT(measured, 0.0);
  const double cores = time["core_seconds"].get<double>();
  EXPECT_NEAR(cores, report["summary"]["wall_seconds"].get<double>() *
                         report["summary"]["ranks"][0]["threads"].get<double>(),
              1e-9 * cores);
  EXPECT_NEAR(time["other_seconds"].get<double>(), cores - settle - warmup - measured,
              1e-9 * cores);
  const std::string log = o.err.substr(o.err.rfind('\n', o.err.size() - 2) + 1);
  EXPECT_EQ(log.rfind("time: settling ", 0), 0u) << o.err;
  EXPECT_NE(log.find("core-seconds"), std::string::npos) << log;
}

TEST_F(StudyVerb, ScenesWithoutParticlesRunOneStart) {
  // Deterministic in either mode: a second start would repeat the first and halve the
  // interval's variance for nothing. A peak study runs its starts inside one job.
  const std::string study = write("bare.json", std::string(R"({
  "kind": "peak_over_frequency",
  "base": ")") + GRANUDAMP_CASES + R"(/table1.json",
  "set": { "particles.count": 0, "excitation.mode": "prescribed" },
  "x": { "key": "excitation.amplitude", "values": [0.001] },
  "frequency": { "from": 11.0, "to": 12.0, "step": 0.5, "tolerance": 0.5 },
  "steady_state": { "max_time": 1.0 }
}
)");
  const Outcome o = granudamp("study " + study + " --out " + (dir_ / "bare").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(dir_ / "bare" / "report.json");
  ASSERT_FALSE(report["points"].empty());
  for (const json& p : report["points"]) {
    EXPECT_EQ(p["starts"], 1);
    EXPECT_FALSE(p.contains("start_results"));
  }
  EXPECT_EQ(report["summary"]["ran"], report["points"].size());
}

TEST_F(StudyVerb, StudyPointsDoNotDependOnTheJobCount) {
  // Without continuation every point is its own job, so two jobs really run side by side.
  const std::string study =
      write("study.json", smallStudy(R"(, "continuation": { "enabled": false })"));
  ASSERT_EQ(granudamp("study " + study + " --jobs 1 --out " + (dir_ / "one").string()).exitCode, 0);
  ASSERT_EQ(granudamp("study " + study + " --jobs 2 --out " + (dir_ / "two").string()).exitCode, 0);
  const json one = readJson(dir_ / "one" / "report.json");
  const json two = readJson(dir_ / "two" / "report.json");
  EXPECT_EQ(comparable(one["points"]), comparable(two["points"]));
  EXPECT_EQ(one["curves"], two["curves"]);
}

TEST_F(StudyVerb, KilledStudyResumesRunningOnlyTheMissingPoints) {
  const std::string study = write("study.json", smallStudy());
  const std::string out = (dir_ / "resumed").string();
  // The hook ends the process abruptly after two points, like a kill.
  const Outcome killed =
      granudamp("study " + study + " --out " + out, "GRANUDAMP_TEST_STOP_AFTER_RUNS=2");
  EXPECT_EQ(killed.exitCode, 3);
  EXPECT_FALSE(fs::exists(fs::path(out) / "report.json"));
  int finished = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(out) / "points")) {
    finished += entry.path().extension() == ".json";
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos);  // nothing half-written
  }
  EXPECT_EQ(finished, 2);

  const Outcome resumed = granudamp("study " + study + " --out " + out);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  // Two starts a point, each a chain: 6 runs, of which the kill left 2.
  EXPECT_NE(resumed.out.find("3 points (4 run, 2 cached)"), std::string::npos) << resumed.out;
  const Outcome whole = granudamp("study " + study + " --out " + (dir_ / "whole").string());
  ASSERT_EQ(whole.exitCode, 0);
  const json a = readJson(fs::path(out) / "report.json");
  const json b = readJson(dir_ / "whole" / "report.json");
  EXPECT_EQ(comparable(a["points"]), comparable(b["points"]));
  EXPECT_EQ(a["curves"], b["curves"]);

  // A changed input invalidates only what depends on it: a fourth frequency at the end of
  // the chain runs alone; a changed precision runs everything again.
  const Outcome extended =
      granudamp("study " + study + " --set x.values=[10.5,11.0,11.5,12.0] --out " + out);
  ASSERT_EQ(extended.exitCode, 0) << extended.err;
  EXPECT_NE(extended.out.find("4 points (2 run, 6 cached)"), std::string::npos) << extended.out;
  const Outcome retuned =
      granudamp("study " + study + " --set steady_state.precision=0.2 --out " + out);
  EXPECT_NE(retuned.out.find("3 points (6 run, 0 cached)"), std::string::npos) << retuned.out;
}

// A sweep in both directions: two curves, (up) and (down), each a chain in its own order: the
// first point of each starts afresh, every other one from its predecessor in that direction
// (continued_from is the predecessor's key), and the two directions share no point.
TEST_F(StudyVerb, BothDirectionsRunTwoChainsEachFromItsOwnNeighbour) {
  std::string text = smallStudy(R"(, "continuation": { "enabled": true, "direction": "both" })");
  const std::string maxTime = "\"max_time\": 1.5";
  text.replace(text.find(maxTime), maxTime.size(), "\"max_time\": 0.6, \"starts\": 1");
  const std::string study = write("study.json", text);
  const fs::path out = dir_ / "both";
  const Outcome o = granudamp("study " + study + " --jobs 2 --out " + out.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(out / "report.json");
  ASSERT_EQ(report["curves"].size(), 2u);
  EXPECT_EQ(report["curves"][0]["label"], "base case (up)");
  EXPECT_EQ(report["curves"][1]["label"], "base case (down)");
  std::map<std::string, std::vector<json>> chains;
  for (const json& p : report["points"]) chains[p["direction"].get<std::string>()].push_back(p);
  ASSERT_EQ(chains["up"].size(), 3u);
  ASSERT_EQ(chains["down"].size(), 3u);
  for (auto& [direction, points] : chains) {
    const bool up = direction == "up";  // a lambda may not capture a structured binding
    std::sort(points.begin(), points.end(), [up](const json& a, const json& b) {
      const double fa = a["excitation.frequency"], fb = b["excitation.frequency"];
      return up ? fa < fb : fa > fb;
    });
    EXPECT_TRUE(points[0]["continued_from"].is_null()) << direction;
    for (std::size_t k = 1; k < points.size(); ++k) {
      EXPECT_EQ(points[k]["continued_from"], points[k - 1]["key"]) << direction << " " << k;
    }
  }
  for (const json& up : chains["up"]) {
    for (const json& down : chains["down"]) EXPECT_NE(up["key"], down["key"]);
  }
}

// A grid of two keys runs a curve for every combination, labelled with the paper's symbols,
// each point carrying its curve's values and simulating that many particles.
TEST_F(StudyVerb, GridCurvesRunEveryCombination) {
  std::string text = smallStudy(
      R"(, "grid": { "particles.count": [10, 20], "excitation.amplitude": [0.0005, 0.001] })");
  const std::string maxTime = "\"max_time\": 1.5";
  text.replace(text.find(maxTime), maxTime.size(), "\"max_time\": 0.4, \"starts\": 1");
  const std::string values = "\"values\": [10.5, 11.0, 11.5]";
  text.replace(text.find(values), values.size(), "\"values\": [11.0]");
  const fs::path out = dir_ / "grid";
  const Outcome o = granudamp("study " + write("study.json", text) + " --jobs 2 --out " +
                              out.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(out / "report.json");
  std::set<std::string> labels;
  for (const json& c : report["curves"]) labels.insert(c["label"].get<std::string>());
  // (The keys in the order of the study's JSON object: by name.)
  EXPECT_EQ(labels, (std::set<std::string>{"a = 0.5 mm, N = 10", "a = 0.5 mm, N = 20",
                                           "a = 1 mm, N = 10", "a = 1 mm, N = 20"}))
      << report["curves"].dump();
  ASSERT_EQ(report["points"].size(), 4u);
  std::set<std::pair<int, double>> combinations;
  for (const json& p : report["points"]) {
    EXPECT_EQ(p["particle_count"], p["particles.count"]);
    combinations.insert({p["particles.count"].get<int>(), p["excitation.amplitude"].get<double>()});
  }
  EXPECT_EQ(combinations.size(), 4u);
}

// A damaged point file (a disk error, a hand edit) is run again, not trusted and not fatal.
TEST_F(StudyVerb, ADamagedPointFileIsRunAgain) {
  const std::string study = write("study.json", smallStudy());
  const fs::path out = dir_ / "damaged";
  ASSERT_EQ(granudamp("study " + study + " --out " + out.string()).exitCode, 0);
  const json whole = readJson(out / "report.json");
  fs::path victim;
  for (const auto& entry : fs::directory_iterator(out / "points")) {
    if (entry.path().extension() == ".json") victim = entry.path();
  }
  ASSERT_FALSE(victim.empty());
  std::ofstream(victim, std::ios::trunc) << "{\"rms_displacement\": ";  // cut short
  const Outcome rerun = granudamp("study " + study + " --out " + out.string());
  ASSERT_EQ(rerun.exitCode, 0) << rerun.err;
  EXPECT_NE(rerun.out.find("3 points (1 run, 5 cached)"), std::string::npos) << rerun.out;
  EXPECT_EQ(comparable(readJson(out / "report.json")["points"]), comparable(whole["points"]));
  EXPECT_NO_THROW((void)readJson(victim)) << "the point file is whole again";
}

// SIGTERM (Slurm's time limit, scancel) on a study of one process: the points in flight are
// checkpointed, the report of what is done is written (summary.complete false), exit 143; the
// same command resumes the checkpointed points and ends with an uninterrupted study's points.
TEST_F(StudyVerb, SigtermedStudyReportsWhatIsDoneAndResumesItsPointsInFlight) {
  std::string text = smallStudy();
  const std::string small = "\"particles.count\": 30";
  text.replace(text.find(small), small.size(),
               "\"particles.count\": 200, \"output.checkpoint.interval\": 0.05");
  const std::string study = write("study.json", text);
  const fs::path out = dir_ / "terminated";
  const Outcome stopped = granudamp("study " + study + " --jobs 2 --out " + out.string(), "",
                                    "timeout --preserve-status -s TERM 2");
  ASSERT_EQ(stopped.exitCode, 143) << stopped.err;
  EXPECT_NE(stopped.err.find("stopped by signal 15"), std::string::npos) << stopped.err;
  const json partial = readJson(out / "report.json");
  EXPECT_EQ(partial["summary"]["complete"], false);
  EXPECT_EQ(partial["summary"]["stopped_by_signal"], 15);
  int checkpoints = 0;
  for (const auto& entry : fs::directory_iterator(out / "points")) {
    checkpoints += entry.path().extension() == ".checkpoint";
  }
  EXPECT_GE(checkpoints, 1) << "a point was in flight at 2 s of a 5 s study";

  const Outcome resumed = granudamp("study " + study + " --jobs 2 --out " + out.string());
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("(resumed from its checkpoint)"), std::string::npos) << resumed.err;
  for (const auto& entry : fs::directory_iterator(out / "points")) {
    EXPECT_NE(entry.path().extension(), ".checkpoint") << "a finished point keeps none";
  }
  const Outcome whole = granudamp("study " + study + " --jobs 2 --out " + (dir_ / "whole").string());
  ASSERT_EQ(whole.exitCode, 0);
  const json a = readJson(out / "report.json");
  const json b = readJson(dir_ / "whole" / "report.json");
  EXPECT_EQ(a["summary"]["complete"], true);
  EXPECT_EQ(comparable(a["points"]), comparable(b["points"]));
  EXPECT_EQ(a["curves"], b["curves"]);
}

// A peak study of the bare oscillator (no particles: its peak is at 11.77 Hz) over primary
// damping `values`, from `from` to `to` Hz on a 0.5 Hz grid, refined to 0.02 Hz.
std::string barePeakStudy(const std::string& values, double from, double to) {
  return std::string(R"({
  "kind": "peak_over_frequency",
  "base": ")") + GRANUDAMP_CASES + R"(/table1.json",
  "set": { "particles.count": 0 },
  "x": { "key": "primary.damping", "values": )" + values + R"( },
  "frequency": { "from": )" + std::to_string(from) + R"(, "to": )" + std::to_string(to) +
         R"(, "step": 0.5, "tolerance": 0.02 },
  "steady_state": { "block_periods": 2, "max_time": 1.0 }
}
)";
}

TEST_F(StudyVerb, PeakStudyRefinesAroundTheCoarseMaximum) {
  const std::string study = write("peak.json", barePeakStudy("[0.5, 1.0]", 11.0, 12.5));
  const Outcome o = granudamp("study " + study + " --out " + (dir_ / "peak").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(dir_ / "peak" / "report.json");
  const json& curve = report["curves"][0];
  EXPECT_EQ(curve["x_key"], "primary.damping");
  ASSERT_EQ(curve["peak_frequency"].size(), 2u);
  // Without particles the peak of |x| is the damped oscillator's: 11.77 Hz, refined from
  // the 0.5 Hz grid to within the 0.02 Hz bracket.
  for (const json& f : curve["peak_frequency"]) EXPECT_NEAR(f.get<double>(), 11.77, 0.02);
  EXPECT_EQ(curve["peak_bracketed"], json::parse("[true, true]"));
  // More damping, a lower peak.
  EXPECT_GT(curve["y"][0].get<double>(), curve["y"][1].get<double>());
  int refined = 0;
  for (const json& p : report["points"]) refined += p["role"] == "refine";
  EXPECT_GE(refined, 2 * 5);
}

// A range that ends below the resonance (the bare oscillator's, 11.77 Hz): the maximum is the
// range's top, reported as not bracketed (the true peak may lie beyond), and nothing is
// refined.
TEST_F(StudyVerb, PeakStudyWithTheMaximumAtTheRangesEndSaysItIsNotBracketed) {
  const std::string study = write("edge.json", barePeakStudy("[1.0]", 9.0, 10.0));
  const Outcome o = granudamp("study " + study + " --out " + (dir_ / "edge").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(dir_ / "edge" / "report.json");
  const json& curve = report["curves"][0];
  EXPECT_EQ(curve["peak_bracketed"], json::parse("[false]"));
  EXPECT_EQ(curve["peak_frequency"], json::parse("[10.0]"));
  for (const json& p : report["points"]) EXPECT_NE(p["role"], "refine") << p.dump();
  EXPECT_EQ(report["points"].size(), 3u);
}

// A frequency response refines each curve's grid maximum with the peak studies' search: the
// bare oscillator's to 11.77 Hz from a 0.5 Hz grid, exactly the peak a peak study of the same
// grid finds (the same points: that study, run on the same folder, simulates nothing), and a
// bed's whose refined peak is an evaluated point at least as high as its grid's, inside its
// own frequency interval. The curve itself stays the grid.
TEST_F(StudyVerb, FrequencyResponseRefinesEachCurvesPeakAsAPeakStudyWould) {
  const std::string response = write("response.json", R"({
  "kind": "frequency_response",
  "base": ")" + std::string(GRANUDAMP_CASES) + R"(/table1.json",
  "x": { "key": "excitation.frequency", "from": 11.0, "to": 12.5, "step": 0.5 },
  "peak": { "tolerance": 0.02 },
  "curves": [ { "label": "bare", "set": { "particles.count": 0 } },
              { "label": "bed", "set": { "particles.count": 30 } } ],
  "steady_state": { "block_periods": 2, "max_time": 1.0 }
})");
  const fs::path out = dir_ / "response";
  const Outcome o = granudamp("study " + response + " --out " + out.string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json report = readJson(out / "report.json");
  ASSERT_EQ(report["curves"].size(), 2u);
  int refined = 0;
  for (const json& p : report["points"]) refined += p["role"] == "refine";
  EXPECT_GE(refined, 8) << "the bare curve alone takes eight golden sections to 0.02 Hz";
  for (const json& curve : report["curves"]) {
    ASSERT_EQ(curve["x"].size(), 4u) << curve["label"];
    ASSERT_TRUE(curve.contains("peak")) << curve["label"];
    const json& peak = curve["peak"];
    EXPECT_TRUE(peak["bracketed"].get<bool>());
    EXPECT_LE(peak["frequency_low"].get<double>(), peak["frequency"].get<double>());
    EXPECT_GE(peak["frequency_high"].get<double>(), peak["frequency"].get<double>());
    EXPECT_LE(peak["rms_ci_low"].get<double>(), peak["rms_displacement"].get<double>());
    EXPECT_GE(peak["rms_ci_high"].get<double>(), peak["rms_displacement"].get<double>());
    for (const json& y : curve["y"]) EXPECT_GE(peak["rms_displacement"].get<double>(), y.get<double>());
  }
  const json& bare = report["curves"][0]["peak"];
  EXPECT_NEAR(bare["frequency"].get<double>(), 11.77, 0.02);
  // At preview a point warns of its energy balance past the preset's 1%, not the run's 0.1%:
  // its 8 steps a contact put these between the two.
  int betweenTheLimits = 0;
  for (const json& p : report["points"]) {
    const double error = p["energy_balance_error"].get<double>();
    bool warned = false;
    for (const json& w : p["warnings"]) warned = warned || w["code"] == "energy_balance";
    EXPECT_EQ(warned, error > 0.01) << p.dump();
    betweenTheLimits += error > 1e-3 && error <= 0.01;
  }
  EXPECT_GT(betweenTheLimits, 0);

  const std::string peakStudy = write("peak.json", barePeakStudy("[0.116]", 11.0, 12.5));
  const Outcome again = granudamp("study " + peakStudy + " --out " + out.string());
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.out.find("(0 run,"), std::string::npos) << again.out;
  const json found = readJson(out / "report.json")["curves"][0];
  EXPECT_EQ(found["peak_frequency"][0], bare["frequency"]);
  EXPECT_EQ(found["y"][0], bare["rms_displacement"]);
  EXPECT_EQ(found["peak_frequency_low"][0], bare["frequency_low"]);
  EXPECT_EQ(found["peak_frequency_high"][0], bare["frequency_high"]);
}

// A failed grid point ends its curve's refinement, not its grid: every point of the curve
// whose step is too long runs (and fails, with its diagnosis), its peak is not refined, and
// the other curve's grid and peak are whole.
TEST_F(StudyVerb, AFailedGridPointLeavesTheRestOfTheGridToRun) {
  const std::string study = write("failing.json", smallStudy(R"(,
  "x": { "key": "excitation.frequency", "values": [11.0, 11.5, 12.0] },
  "curves": [ { "label": "fits", "set": {} },
              { "label": "step too long",
                "set": { "time.impact_speed": 0.0001, "time.steps_per_contact": 10 } } ])"));
  const Outcome o = granudamp("study " + study + " --out " + (dir_ / "out").string());
  EXPECT_EQ(o.exitCode, 1) << o.err;
  for (const char* f : {"11", "11.5", "12"}) {
    EXPECT_NE(o.err.find(std::string("failed point: curve 'step too long', excitation.frequency = ") +
                         f + ", f = " + f + " Hz: unstable simulation"),
              std::string::npos)
        << o.err;
  }
  const json report = readJson(dir_ / "out" / "report.json");
  ASSERT_EQ(report["curves"].size(), 2u);
  EXPECT_EQ(report["curves"][0]["x"].size(), 3u);
  EXPECT_FALSE(report["curves"][1].contains("peak"));
}

TEST_F(StudyVerb, BadStudyIsRefusedBeforeAnythingRuns) {
  const std::string out = (dir_ / "never").string();
  const auto refused = [&](const std::string& extra, const std::string& options,
                           const std::string& message) {
    const std::string study = write("study.json", smallStudy(extra));
    const Outcome o = granudamp("study " + study + " " + options + " --out " + out);
    EXPECT_EQ(o.exitCode, 2) << extra << options;
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out));
  };
  refused(R"(, "grid": { "particles.colour": ["red"] })", "",
          "study.json: /grid/particles.colour: not a case key, got \"particles.colour\"");
  refused(R"(, "curves": [ { "label": "crowded", "set": { "particles.count": 5000 } } ])", "",
          "study.json (curve 'crowded', excitation.frequency = 10.5): /particles/count: 5000 "
          "particles of radius 0.003 m do not fit: the placement lattice holds 393");
  refused(R"(, "curves": [ { "label": "odd", "set": { "contact.friction": -1 } } ])", "",
          "study.json (curve 'odd', excitation.frequency = 10.5): /contact/friction: must be >= 0 "
          "and <= 100, got -1");
  refused("", "--set 'x={\"key\":\"excitation.frequency\",\"from\":12,\"to\":11,\"step\":0.5}'",
          "study.json: /x: empty range: to (11) is below from (12)");
  refused("", "--set excitation.frequency=3", "the study varies this key");
  // The count and the mass ratio are one quantity: setting one where curves vary the other
  // would be lost.
  refused(R"(, "curves": [ { "label": "a", "set": { "particles.mass_ratio": 0.02 } } ])",
          "--set particles.count=5", "--set particles.count: the study varies this key");
  refused(R"(, "curves": [ { "label": "b", "set": { "excitation.frequency": 9 } } ])", "",
          "curve 'b' sets excitation.frequency, which the sweep sets");
}

}  // namespace

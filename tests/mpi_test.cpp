// `mpirun -np N granudamp study` as a cluster user meets it: the same report as one process,
// a failing point reported without a hang, a killed job resumed on another number of ranks,
// bad input refused once. Three ranks on this machine's cores (--oversubscribe).
#include <nlohmann/json.hpp>

#include "study_fixture.hpp"

namespace {

using namespace granudamp_test;
using nlohmann::json;

// A hung job fails the test (exit 124) instead of hanging it.
std::string ranks(int n) {
  return "timeout 300 " + std::string(GRANUDAMP_MPIEXEC) + " " GRANUDAMP_MPIEXEC_FLAGS " -np " +
         std::to_string(n);
}

// Two curves; without continuation every point is its own job, so six jobs for three ranks.
// Per-start jobs (a refined peak would run a curve's starts in one job).
std::string twoCurveStudy(bool continuation) {
  return smallStudy(std::string(R"(,
  "curves": [ { "label": "30 spheres", "set": {} },
              { "label": "15 spheres", "set": { "particles.count": 15 } } ],
  "peak": { "refine": false },
  "continuation": { "enabled": )") + (continuation ? "true" : "false") + " }");
}

// The report without what measures the machine: timings, host, ranks.
json comparableReport(json report) {
  report["points"] = comparable(report["points"]);
  report.erase("machine");
  report["summary"].erase("wall_seconds");
  report["summary"].erase("ranks");
  report["summary"].erase("time");
  return report;
}

// points.csv without its wall_seconds column (no field of these studies holds a comma).
std::string withoutWallSeconds(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, result;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), "wall_seconds") - header.begin();
  EXPECT_LT(column, static_cast<long>(header.size()));
  for (in.seekg(0); std::getline(in, line);) {
    std::istringstream fields(line);
    int k = 0;
    for (std::string field; std::getline(fields, field, ','); ++k) {
      if (k != column) result += field + ",";
    }
    result += "\n";
  }
  return result;
}

TEST_F(StudyVerb, StudyOnThreeRanksWritesWhatOneProcessWrites) {
  const std::string study = write("two.json", twoCurveStudy(false));
  const Outcome one = granudamp("study " + study + " --jobs 2 --out " + (dir_ / "one").string());
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const Outcome three =
      granudamp("study " + study + " --jobs 1 --out " + (dir_ / "three").string(), "", ranks(3));
  ASSERT_EQ(three.exitCode, 0) << three.err;
  EXPECT_NE(three.err.find("3 ranks x 1 jobs"), std::string::npos) << three.err;
  // Two starts a point: twelve runs.
  EXPECT_NE(three.out.find("6 points (12 run, 0 cached)"), std::string::npos) << three.out;

  const json a = readJson(dir_ / "one" / "report.json");
  const json b = readJson(dir_ / "three" / "report.json");
  EXPECT_EQ(comparableReport(a), comparableReport(b));
  EXPECT_EQ(withoutWallSeconds(slurp(dir_ / "one" / "points.csv")),
            withoutWallSeconds(slurp(dir_ / "three" / "points.csv")));
  EXPECT_EQ(slurp(dir_ / "one" / "two.png"), slurp(dir_ / "three" / "two.png"));
  ASSERT_FALSE(slurp(dir_ / "one" / "two.png").empty());

  // Every rank's share of the work is in the report, and the shares add up.
  const json& load = b["summary"]["ranks"];
  ASSERT_EQ(load.size(), 3u);
  // A rank's busy time is its jobs' wall time: it holds the runs' wall seconds (the points'
  // records) and little else, and its fraction is of the study's wall time.
  int jobs = 0, points = 0;
  double busy = 0.0, runs = 0.0;
  const double wall = b["summary"]["wall_seconds"].get<double>();
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(load[r]["rank"], r);
    EXPECT_EQ(load[r]["threads"], 1);
    EXPECT_FALSE(load[r]["host"].get<std::string>().empty());
    const double seconds = load[r]["busy_seconds"].get<double>();
    EXPECT_NEAR(load[r]["busy_fraction"].get<double>(), seconds / wall, 1e-9);
    EXPECT_LE(seconds, wall);
    busy += seconds;
    jobs += load[r]["jobs"].get<int>();
    points += load[r]["points"].get<int>();
  }
  for (const json& p : b["points"]) runs += p["wall_seconds"].get<double>();
  EXPECT_GE(busy, runs);
  EXPECT_LE(busy, 1.2 * runs + 0.5) << "busy " << busy << " s, runs " << runs << " s";
  EXPECT_EQ(jobs, 12);    // a point's starts are jobs of their own without continuation
  EXPECT_EQ(points, 12);  // runs: each start of each point
  ASSERT_EQ(a["summary"]["ranks"].size(), 1u);
  EXPECT_EQ(a["summary"]["ranks"][0]["points"], 12);
}

// Threads inside ranks: two ranks of two jobs each write what one process writes, and the
// report says each rank ran on two threads.
TEST_F(StudyVerb, StudyOnTwoRanksOfTwoJobsWritesWhatOneProcessWrites) {
  const std::string study = write("two.json", twoCurveStudy(false));
  const Outcome one = granudamp("study " + study + " --jobs 1 --out " + (dir_ / "one").string());
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const Outcome two =
      granudamp("study " + study + " --jobs 2 --out " + (dir_ / "two").string(), "", ranks(2));
  ASSERT_EQ(two.exitCode, 0) << two.err;
  EXPECT_NE(two.err.find("2 ranks x 2 jobs"), std::string::npos) << two.err;
  const json a = readJson(dir_ / "one" / "report.json");
  const json b = readJson(dir_ / "two" / "report.json");
  EXPECT_EQ(comparableReport(a), comparableReport(b));
  const json& load = b["summary"]["ranks"];
  ASSERT_EQ(load.size(), 2u);
  int points = 0;
  for (const json& rank : load) {
    EXPECT_EQ(rank["threads"], 2);
    points += rank["points"].get<int>();
  }
  EXPECT_EQ(points, 12);
}

TEST_F(StudyVerb, PeakStudyOnThreeRanksWritesWhatOneProcessWrites) {
  // Six peak searches, each a chain of coarse and refining points continued from each other.
  const std::string study = write("peak.json", std::string(R"({
  "kind": "peak_over_frequency",
  "base": ")") + GRANUDAMP_CASES + R"(/table1.json",
  "set": { "particles.count": 20, "time.settle": 0.1 },
  "x": { "key": "cavity.length", "values": [0.05, 0.058, 0.07] },
  "curves": [ { "label": "a = 1 mm", "set": {} },
              { "label": "a = 0.5 mm", "set": { "excitation.amplitude": 0.0005 } } ],
  "frequency": { "from": 11.0, "to": 12.0, "step": 0.5, "tolerance": 0.2 },
  "steady_state": { "block_periods": 2, "max_time": 0.8 }
}
)");
  const Outcome one = granudamp("study " + study + " --jobs 2 --out " + (dir_ / "one").string());
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const Outcome three =
      granudamp("study " + study + " --jobs 1 --out " + (dir_ / "three").string(), "", ranks(3));
  ASSERT_EQ(three.exitCode, 0) << three.err;
  const json a = readJson(dir_ / "one" / "report.json");
  const json b = readJson(dir_ / "three" / "report.json");
  EXPECT_EQ(comparableReport(a), comparableReport(b));
  ASSERT_EQ(b["curves"].size(), 2u);
  EXPECT_EQ(b["curves"][0]["peak_frequency"].size(), 3u);
  for (const char* png : {"peak.png", "peak_peak_frequency.png"}) {
    EXPECT_EQ(slurp(dir_ / "one" / png), slurp(dir_ / "three" / png)) << png;
  }
}

TEST_F(StudyVerb, FailingPointOnAnyRankIsReportedAndTheJobEnds) {
  // A step ten times the contact time of the real impacts: the run stops with a diagnosis.
  const std::string study = write("failing.json", smallStudy(R"(,
  "curves": [ { "label": "fits", "set": {} },
              { "label": "step too long",
                "set": { "time.impact_speed": 0.0001, "time.steps_per_contact": 10 } } ],
  "continuation": { "enabled": false })"));
  const Outcome o = granudamp("study " + study + " --jobs 1 --out " + (dir_ / "out").string(),
                              "", ranks(3));
  EXPECT_EQ(o.exitCode, 1) << o.err;
  for (const char* f : {"10.5", "11", "11.5"}) {
    EXPECT_NE(o.err.find(std::string("failed point: curve 'step too long', excitation.frequency = ") +
                         f + ", f = " + f + " Hz: unstable simulation: overlap / radius"),
              std::string::npos)
        << o.err;
  }
  const json report = readJson(dir_ / "out" / "report.json");
  EXPECT_EQ(report["summary"]["failed"], 3);
  EXPECT_EQ(report["summary"]["points"], 6);
  for (const json& p : report["points"]) {
    EXPECT_EQ(p.contains("error"), p["curve"] == "step too long") << p.dump();
  }
}

TEST_F(StudyVerb, JobThatCannotGoOnEndsEveryRankWithItsReason) {
  // A chain whose next point must start from an end state that is no longer readable.
  const std::string study = write("chain.json", twoCurveStudy(true));
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(granudamp("study " + study + " --out " + out).exitCode, 0);
  const json report = readJson(fs::path(out) / "report.json");
  const std::string first = report["points"][0]["key"], second = report["points"][1]["key"];
  std::ofstream(fs::path(out) / "points" / (first + ".state")) << "not a state";
  fs::remove(fs::path(out) / "points" / (second + ".json"));

  const Outcome o = granudamp("study " + study + " --jobs 1 --out " + out, "", ranks(3));
  EXPECT_EQ(o.exitCode, 1) << o.err;
  EXPECT_NE(o.err.find("curve '30 spheres', sweep of 3 frequencies from 10.5 Hz: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(first + ".state: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("delete it and its .json to run that point again"), std::string::npos);
}

TEST_F(StudyVerb, KilledJobResumesOnAnotherNumberOfRanks) {
  const std::string study = write("chain.json", twoCurveStudy(true));
  const std::string out = (dir_ / "resumed").string();
  // The hook ends a rank abruptly after two points, like a kill; mpirun ends the others.
  const Outcome killed = granudamp("study " + study + " --jobs 1 --out " + out,
                                   "GRANUDAMP_TEST_STOP_AFTER_RUNS=2", ranks(3));
  EXPECT_NE(killed.exitCode, 0);
  EXPECT_NE(killed.exitCode, 124) << "the job hung";
  EXPECT_FALSE(fs::exists(fs::path(out) / "report.json"));
  int finished = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(out) / "points")) {
    finished += entry.path().extension() == ".json";
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos);  // nothing half-written
  }
  EXPECT_GE(finished, 2);
  EXPECT_LT(finished, 12);  // of 6 points x 2 starts

  const Outcome resumed = granudamp("study " + study + " --jobs 1 --out " + out, "", ranks(2));
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("6 points (" + std::to_string(12 - finished) + " run, " +
                             std::to_string(finished) + " cached)"),
            std::string::npos)
      << resumed.out;
  ASSERT_EQ(granudamp("study " + study + " --out " + (dir_ / "whole").string()).exitCode, 0);
  const json a = readJson(fs::path(out) / "report.json");
  const json b = readJson(dir_ / "whole" / "report.json");
  EXPECT_EQ(comparable(a["points"]), comparable(b["points"]));
  EXPECT_EQ(a["curves"], b["curves"]);
}

TEST_F(StudyVerb, TerminatedJobSaysWhatWasInFlightAndResumes) {
  // Nine points of about a second each on three ranks. Once the first is written, rank 0 gets
  // SIGTERM, as every task does from Slurm's time limit or scancel (sent to the rank itself:
  // through mpirun, its last words may not be forwarded before mpirun goes).
  const std::string study = write("long.json", smallStudy(R"(,
  "peak": { "refine": false },
  "continuation": { "enabled": false })"));
  const std::string out = (dir_ / "out").string();
  const std::string terminate = write("terminate.sh", R"SH(#!/bin/sh
out=$1; shift
"$@" &
for i in $(seq 600); do
  [ -n "$(ls "$out/points" 2>/dev/null | grep json)" ] && break
  sleep 0.1
done
for p in $(pgrep -f -- "--out $out"); do
  tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=0' && kill -TERM $p
done
wait $!
)SH");
  const std::string args = "study " + study +
                           " --set particles.count=60 --set steady_state.max_time=3 "
                           "--set x.values=[10,10.25,10.5,10.75,11,11.25,11.5,11.75,12] "
                           "--jobs 1 --out " + out;
  const Outcome stopped = granudamp(args, "", "sh " + terminate + " " + out + " " + ranks(3));
  EXPECT_NE(stopped.exitCode, 0);
  EXPECT_NE(stopped.err.find("granudamp: stopped by signal 15; finished points are kept in " +
                             out + "/points"),
            std::string::npos)
      << stopped.err;
  EXPECT_NE(stopped.err.find("jobs in flight:\n  rank "), std::string::npos) << stopped.err;
  // Stopped in order, as a study of one process stops: the report of what is done.
  const json partial = readJson(fs::path(out) / "report.json");
  EXPECT_EQ(partial["summary"]["complete"], false);
  EXPECT_EQ(partial["summary"]["stopped_by_signal"], 15);

  const Outcome resumed = granudamp(args, "", ranks(2));
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("9 points ("), std::string::npos) << resumed.out;
  // What the terminated and resumed job wrote is what one uninterrupted process writes.
  const std::string whole = (dir_ / "whole").string();
  std::string uninterrupted = args;
  uninterrupted.replace(uninterrupted.find("--jobs 1 --out " + out), std::string::npos,
                        "--jobs 2 --out " + whole);
  ASSERT_EQ(granudamp(uninterrupted).exitCode, 0);
  // (The points and curves: the summary counts the resumed job's reused point.)
  const json resumedReport = comparableReport(readJson(fs::path(out) / "report.json"));
  const json wholeReport = comparableReport(readJson(fs::path(whole) / "report.json"));
  EXPECT_EQ(resumedReport["points"], wholeReport["points"]);
  EXPECT_EQ(resumedReport["curves"], wholeReport["curves"]);
}

TEST_F(StudyVerb, RankThatReadsAnotherStudyIsRefusedAndNothingIsWritten) {
  // Rank 0 and ranks 1-2 started with different settings, as nodes that see different files.
  const std::string study = write("small.json", smallStudy());
  const std::string out = (dir_ / "out").string();
  const std::string rankZero = ranks(1) + " " + GRANUDAMP_EXE + " study " + study +
                               " --out " + out + " : -np 2";
  const Outcome o = granudamp("study " + study + " --set time.settle=0.2 --out " + out, "",
                              rankZero);
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_NE(o.err.find("the study resolves differently here than on rank 0"), std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StudyVerb, UnusableOutputDirectoryEndsEveryRank) {
  const std::string study = write("small.json", smallStudy());
  write("file", "not a directory");
  const Outcome o =
      granudamp("study " + study + " --out " + (dir_ / "file" / "out").string(), "", ranks(3));
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_NE(o.err.find("cannot create the directory"), std::string::npos) << o.err;
}

TEST_F(StudyVerb, BadStudyIsRefusedOnceAndNothingIsWritten) {
  const std::string study = write("bad.json", smallStudy(R"(, "fidelity": "sloppy")"));
  const std::string out = (dir_ / "out").string();
  const Outcome o = granudamp("study " + study + " --out " + out, "", ranks(3));
  EXPECT_EQ(o.exitCode, 2) << o.err;
  const std::string needle = "/fidelity";
  const std::size_t at = o.err.find(needle);
  ASSERT_NE(at, std::string::npos) << o.err;
  EXPECT_EQ(o.err.find(needle, at + 1), std::string::npos) << "said more than once:\n" << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StudyVerb, OnlyStudyRunsOverRanks) {
  const std::string out = (dir_ / "run").string();
  const Outcome o = granudamp("run " + std::string(GRANUDAMP_CASES) + "/table1.json --out " + out,
                              "", ranks(2));
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_NE(o.err.find("only 'study' runs over MPI ranks; start 'run' without mpirun or srun"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

// A full disk (`ulimit -f`) under `granudamp study`, and with it a run's time series and a
// render's frames: the file named, nothing half-written, a rerun completes. In the cli program
// (the study verb's other end-to-end tests are study_test's).
#include <string>

#include "cli_fixture.hpp"
#include "quick_case.hpp"

namespace {

using namespace granudamp_test;

// A full disk, made by a file-size limit (`ulimit -f`, 512-byte blocks; granudamp ignores
// SIGXFSZ so the write fails instead of the process dying): a clear error naming the file,
// exit 1, nothing half-written under a name a reader would take for whole, and a rerun with
// the space back completes from what was kept.
TEST_F(StudyVerb, FullDiskNamesTheFileLeavesNothingHalfWrittenAndARerunCompletes) {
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

}  // namespace

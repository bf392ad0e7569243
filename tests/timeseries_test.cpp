// DIR/timeseries.csv of `granudamp run` (issue 18): its rows agree with result.json (the
// r.m.s., its interval over the periods, the power), it can be turned off, a bad interval is
// refused, and a killed run leaves whole rows.
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include "output_analysis.hpp"
#include "study_fixture.hpp"

namespace {

using namespace granudamp_test;
using nlohmann::json;

struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& column) const {
    const auto c = std::find(columns.begin(), columns.end(), column) - columns.begin();
    return rows[row][static_cast<std::size_t>(c)];
  }
};

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

Series readSeries(const fs::path& path) {
  std::stringstream in(slurp(path));
  Series s;
  std::string line;
  std::getline(in, line);
  s.columns = fields(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& f : fields(line)) row.push_back(std::stod(f));
    s.rows.push_back(row);
  }
  return s;
}

const std::string kShortRun = std::string(GRANUDAMP_CASES) +
                              "/table1.json --set time.settle=0.05 --set time.duration=1.0";

TEST_F(RunVerb, TimeSeriesAgreesWithResultJson) {
  const Outcome o = granudamp("run " + kShortRun + " --out " + (dir_ / "run").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const json r = readJson(dir_ / "run" / "result.json");
  const Series s = readSeries(dir_ / "run" / "timeseries.csv");
  EXPECT_EQ(s.columns, (std::vector<std::string>{"t", "x", "v", "u", "force", "power",
                                                 "bed_kinetic", "floor_contacts", "wall_work", "drive_force"}));
  // Every 1/48 of a period in whole steps, from the excitation's start to its end.
  const double dt = r["time_step"].get<double>();
  const long every = std::lround(1.0 / (48.0 * 11.2) / dt);
  const long steps = r["excited_steps"].get<long>();
  ASSERT_EQ(s.rows.size(), static_cast<std::size_t>(steps / every + 1 + (steps % every != 0)));
  EXPECT_EQ(s.at(0, "t"), 0.0);
  EXPECT_NEAR(s.at(1, "t"), static_cast<double>(every) * dt, 1e-12);
  EXPECT_NEAR(s.rows.back()[0], 1.0, 1e-9);
  // The window's rows: their r.m.s., per-period blocks' interval, and mean power.
  const double t0 = r["measurement_window"][0].get<double>();
  const double t1 = r["measurement_window"][1].get<double>();
  const int periods = r["measurement_periods"].get<int>();
  ASSERT_GE(periods, 5);
  double squares = 0.0, work = 0.0;
  int inWindow = 0;
  std::vector<double> blockSquares(static_cast<std::size_t>(periods), 0.0);
  std::vector<int> blockRows(static_cast<std::size_t>(periods), 0);
  for (std::size_t k = 1; k < s.rows.size(); ++k) {
    const double t = s.at(k, "t");
    if (t <= t0 + 1e-12) continue;
    const double x = s.at(k, "x");
    squares += x * x;
    ++inWindow;
    const auto b = std::min<std::size_t>(
        static_cast<std::size_t>((t - t0) / (t1 - t0) * periods), blockSquares.size() - 1);
    blockSquares[b] += x * x;
    ++blockRows[b];
    work += s.at(k, "power") * (t - s.at(k - 1, "t"));
  }
  const double rms = std::sqrt(squares / inWindow);
  const double resultRms = r["rms_displacement"].get<double>();
  // 48 samples a period against every step: the sampled r.m.s. is within 0.5%.
  EXPECT_NEAR(rms / resultRms, 1.0, 5e-3);
  std::vector<double> meanSquares;
  for (std::size_t b = 0; b < blockSquares.size(); ++b) meanSquares.push_back(blockSquares[b] / blockRows[b]);
  const granudamp::RmsEstimate blocks = granudamp::estimateRms(meanSquares, 0.95, false);
  const double halfWidth = 0.5 * (r["rms_ci_high"].get<double>() - r["rms_ci_low"].get<double>());
  EXPECT_NEAR(blocks.rms.halfWidth() / halfWidth, 1.0, 0.1);
  // The power column is the mean since the row before: over the window's rows it averages
  // to power_input (the rows start within a sample of the window).
  const double interval = static_cast<double>(every) * dt;  // s, between rows
  const double firstRow = t0 + std::fmod(interval - std::fmod(t0, interval), interval);
  EXPECT_NEAR(work / (t1 - firstRow + interval) / r["power_input"].get<double>(), 1.0, 0.01);
  // The force on the primary is the walls' reaction; the bed has kinetic energy; some
  // spheres touch the floor when the run ends (the bed slides, it does not fly off).
  EXPECT_GT(s.at(s.rows.size() - 1, "bed_kinetic"), 0.0);
  EXPECT_GT(s.at(0, "floor_contacts"), 0.0);
  // Nine significant digits a value.
  EXPECT_NEAR(s.at(s.rows.size() - 1, "wall_work") / r["energy"]["wall_work"].get<double>(), 1.0, 1e-8);
}

TEST_F(RunVerb, TimeSeriesTurnsOffAndRefusesABadInterval) {
  Outcome o = granudamp("run " + kShortRun + " --set output.timeseries.interval=false --out " +
                        (dir_ / "off").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir_ / "off" / "result.json"));
  EXPECT_FALSE(fs::exists(dir_ / "off" / "timeseries.csv"));
  for (const char* bad : {"-1", "true", "\\\"often\\\"", "1e-9"}) {
    o = granudamp("run " + kShortRun + " --set output.timeseries.interval=" + bad + " --out " +
                  (dir_ / "bad").string());
    EXPECT_EQ(o.exitCode, 2) << bad;
    EXPECT_NE(o.err.find("/output/timeseries/interval: "), std::string::npos) << bad << ": " << o.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << bad;
  }
}

TEST_F(RunVerb, KilledRunLeavesWholeRows) {
  const Outcome o = granudamp("run " + std::string(GRANUDAMP_CASES) +
                                  "/table1.json --set time.settle=0.02 --set time.duration=30 --out " +
                                  (dir_ / "killed").string(),
                              "", "timeout -s KILL 2");
  EXPECT_NE(o.exitCode, 0);
  const std::string text = slurp(dir_ / "killed" / "timeseries.csv");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  std::stringstream in(text);
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) EXPECT_EQ(fields(line).size(), 10u) << line;
  EXPECT_GE(rows, 20);  // the run was well under way: what it wrote is kept
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "result.json"));
}

}  // namespace

// The report pieces of a study: a plot from known data (its pixels where the data say), and
// the paper's findings checked on synthetic studies built to pass and to fail each one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "claims.hpp"
#include "design_report.hpp"
#include "output_analysis.hpp"
#include "plot.hpp"
#include "png_io.hpp"
#include "reproduction_page.hpp"
#include "run_warnings.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;

// The equivalent damping ratio inverts the base-excited oscillator's resonance peak: peaks
// found by scanning |X/U| over frequency (independent of the closed-form peak it inverts)
// give back the damping ratios they were made with, and a peak below the support's own
// r.m.s. has none.
TEST(EquivalentDamping, InvertsTheBaseExcitedOscillatorsPeak) {
  const double amplitude = 1e-3;
  for (const double zeta : {0.0027, 0.02, 0.1, 0.4}) {
    double peak = 0.0;
    for (int k = 1; k <= 2'000'000; ++k) {
      const double r = 2.0 * k / 2'000'000.0, d = 2.0 * zeta * r;
      peak = std::max(peak, std::sqrt((1.0 + d * d) / ((1.0 - r * r) * (1.0 - r * r) + d * d)));
    }
    const double rms = amplitude * peak / std::sqrt(2.0);
    EXPECT_NEAR(equivalentDampingRatio(rms, amplitude), zeta, 1e-4 * zeta) << zeta;
  }
  EXPECT_TRUE(std::isnan(equivalentDampingRatio(0.5 * amplitude / std::sqrt(2.0), amplitude)));
}
using nlohmann::json;

bool dark(const Image& image, int column, int row) {
  const std::uint8_t* p = image.pixel(column, row);
  return p[0] < 90 && p[1] < 90 && p[2] < 90;
}

// Any dark pixel within `reach` of (column, row).
bool darkNear(const Image& image, Pixel at, int reach) {
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int c = static_cast<int>(std::lround(at.column)) + dx;
      const int r = static_cast<int>(std::lround(at.row)) + dy;
      if (c >= 0 && r >= 0 && c < image.width && r < image.height && dark(image, c, r)) return true;
    }
  }
  return false;
}

TEST(Plot, CurvePixelsSitWhereTheDataSay) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-plot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.title = "known data";
  spec.xLabel = "x [-]";
  spec.yLabel = "y [-]";
  PlotSeries s;
  s.label = "y = x^2";
  s.x = {1.0, 2.0, 3.0, 4.0};
  s.y = {1.0, 4.0, 9.0, 16.0};
  spec.series = {s};
  fitRanges(spec);
  EXPECT_EQ(spec.xMin, 1.0);
  EXPECT_EQ(spec.xMax, 4.0);
  EXPECT_NEAR(spec.yMax, 17.6, 1e-12);
  renderPlot(spec, dir.string(), "known");
  ASSERT_TRUE(fs::exists(dir / "known.gp"));  // the script with its data stays beside
  const Image image = readPng((dir / "known.png").string());
  EXPECT_EQ(image.width, 960);
  EXPECT_EQ(image.height, 640);
  long darkPixels = 0;
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) darkPixels += dark(image, c, r);
  }
  EXPECT_GT(darkPixels, 2000);  // not blank: axes, text, the curve
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_TRUE(darkNear(image, plotPixel(spec, s.x[i], s.y[i]), 3)) << "point " << i;
  }
  // Inside the axes but far from the curve: background.
  EXPECT_FALSE(darkNear(image, plotPixel(spec, 1.3, 14.0), 3));
  EXPECT_FALSE(darkNear(image, plotPixel(spec, 3.8, 2.0), 3));
  fs::remove_all(dir);
}

// Log-log axes (the bench's plots): markers where the log transform puts them, background
// between them; a log axis that reaches zero is refused instead of drawn.
TEST(Plot, LogAxesPutPointsWhereTheDataSay) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-logplot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.xLabel = "t [s]";
  spec.yLabel = "error [%]";
  spec.xLog = spec.yLog = true;
  PlotSeries s;
  s.label = "rungs";
  s.pointsOnly = true;
  s.x = {2.0, 20.0, 200.0};
  s.y = {50.0, 5.0, 0.5};
  spec.series = {s};
  spec.xMin = 1.0;
  spec.xMax = 1000.0;
  spec.yMin = 0.1;
  spec.yMax = 100.0;
  // A decade is a third of each axis: 20 s sits 0.433 of the way along x.
  const Pixel middle = plotPixel(spec, 20.0, 5.0);
  EXPECT_NEAR(middle.column, (0.10 + std::log10(20.0) / 3.0 * 0.64) * 960, 1e-9);
  renderPlot(spec, dir.string(), "log");
  const Image image = readPng((dir / "log.png").string());
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_TRUE(darkNear(image, plotPixel(spec, s.x[i], s.y[i]), 3)) << "point " << i;
  }
  EXPECT_FALSE(darkNear(image, plotPixel(spec, 6.3, 15.8), 3));  // between markers
  spec.yMin = 0.0;
  EXPECT_THROW(renderPlot(spec, dir.string(), "zero"), PlotError);
  fs::remove_all(dir);
}

// A bare resonance far above the damped curves: the y axis stops at 2.5 times the damped
// maximum (with its 10% headroom), the title says where the bare curve peaks, and gnuplot
// clips the bare curve at the top of the axes instead of drawing it up the page.
TEST(Plot, BareCurveOffScaleIsClippedAndNoted) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-clip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec;
  spec.title = "clipped";
  spec.xLabel = "f [Hz]";
  spec.yLabel = "x rms [mm]";
  PlotSeries bare;  // first: drawn black, so dark() sees it
  bare.label = "without damper";
  bare.bare = true;
  bare.x = {1.0, 1.1, 1.2, 4.0};
  bare.y = {1.0, 20.0, 1.0, 1.0};
  PlotSeries damped;
  damped.label = "with damper";
  damped.x = {1.0, 2.0, 3.0, 4.0};
  damped.y = {1.0, 2.0, 1.5, 1.0};
  spec.series = {bare, damped};
  fitRanges(spec);
  EXPECT_NEAR(spec.yMax, 1.1 * 2.5 * 2.0, 1e-12);
  EXPECT_EQ(spec.note, "off scale: without damper the response peaks at 20 mm");
  renderPlot(spec, dir.string(), "clipped");
  std::ifstream script(dir / "clipped.gp");
  const std::string gp((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  EXPECT_NE(gp.find("(off scale: without damper the response peaks at 20 mm)"), std::string::npos);
  const Image image = readPng((dir / "clipped.png").string());
  // The falling flank inside the axes is drawn ...
  EXPECT_TRUE(darkNear(image, plotPixel(spec, 1.2 - 0.1 * 2.0 / 19.0, 3.0), 3));
  // ... and nothing above the axes in the spike's column (left of the centred title).
  const Pixel top = plotPixel(spec, 1.1, spec.yMax);
  const int column = static_cast<int>(std::lround(top.column));
  for (int r = 0; r < static_cast<int>(top.row) - 4; ++r) {
    for (int c = column - 6; c <= column + 6; ++c) {
      ASSERT_FALSE(dark(image, c, r)) << "drawn above the axes at column " << c << ", row " << r;
    }
  }
  // Without a bare series nothing is clipped or noted.
  spec.series = {damped};
  spec.note.clear();
  fitRanges(spec);
  EXPECT_NEAR(spec.yMax, 1.1 * 2.0, 1e-12);
  EXPECT_TRUE(spec.note.empty());
  fs::remove_all(dir);
}

TEST(Plot, RelativeFolderWorks) {
  const std::string dir = "granudamp-plot-relative-" + std::to_string(::getpid());
  fs::create_directories(dir);
  PlotSpec spec;
  PlotSeries line;
  line.label = "a line";
  line.x = line.y = {0.0, 1.0};
  spec.series = {line};
  fitRanges(spec);
  renderPlot(spec, dir, "relative");
  EXPECT_EQ(readPng((fs::path(dir) / "relative.png").string()).width, 960);
  fs::remove_all(dir);
}

TEST(Plot, MissingGnuplotIsAClearError) {
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  PlotSpec spec;
  try {
    renderPlot(spec, fs::temp_directory_path().string(), "granudamp-no-gnuplot");
    ADD_FAILURE() << "no error";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
  }
  setenv("PATH", path.c_str(), 1);
  fs::remove(fs::temp_directory_path() / "granudamp-no-gnuplot.gp");
}

// A minimal report.json: curves of (x, y) in SI, each with its swept parameters.
struct SyntheticCurve {
  std::string label;
  json parameters;  // e.g. {"particles.mass_ratio": 0.092}
  std::vector<double> x, y;
  int particles = 200;
  double relative = 0.0;  // each point's interval: y (1 +- relative)
};

json report(const std::vector<SyntheticCurve>& curves) {
  json r = {{"points", json::array()}, {"curves", json::array()}};
  for (const SyntheticCurve& c : curves) {
    json point = c.parameters;
    point["curve"] = c.label;
    point["direction"] = "up";
    point["particle_count"] = c.particles;
    r["points"].push_back(point);
    std::vector<double> low, high;
    for (const double y : c.y) {
      low.push_back(y * (1.0 - c.relative));
      high.push_back(y * (1.0 + c.relative));
    }
    r["curves"].push_back({{"label", c.label}, {"curve", c.label}, {"direction", "up"},
                           {"x", c.x}, {"y", c.y}, {"y_ci_low", low}, {"y_ci_high", high}});
  }
  return r;
}

ClaimVerdict verdict(const ReproductionData& data, int number) {
  for (const ClaimCheck& c : checkClaims(data)) {
    if (c.number == number) return c.verdict;
  }
  return ClaimVerdict::NotRun;
}

const std::vector<double> kFrequencies = {10.0, 11.0, 12.0};
const std::vector<double> kLengths = {0.05, 0.07, 0.09};

// The warnings that come from a run's numbers, at and past their limits: each code once, its
// value and limit, nothing below the limits. (The case's own warnings are cli_test's.)
TEST(RunWarnings, MeasuredNumbersPastTheirLimitsAreNamedWithValueAndLimit) {
  const LoadedCase loaded = resolveCase(nlohmann::json{{"schema_version", 1}}, "warnings test");
  RunFacts quiet;
  quiet.maxOverlapRatio = kHertzOverlapLimit;
  quiet.energyBalanceError = kEnergyBalanceLimit;
  quiet.reachedPrecision = true;
  EXPECT_TRUE(runWarnings(loaded, quiet).empty());
  RunFacts loud = quiet;
  loud.maxOverlapRatio = 0.08;
  loud.energyBalanceError = 2e-3;
  loud.particlesOutside = 3;
  loud.reachedPrecision = false;
  loud.relativeHalfWidth = 0.07;
  loud.precision = 0.03;
  std::map<std::string, RunWarning> byCode;
  for (const RunWarning& w : runWarnings(loaded, loud)) {
    EXPECT_TRUE(byCode.emplace(w.code, w).second) << w.code << " twice";
  }
  ASSERT_EQ(byCode.count("hertz_overlap"), 1u);
  EXPECT_EQ(byCode["hertz_overlap"].value, 0.08);
  EXPECT_EQ(byCode["hertz_overlap"].limit, kHertzOverlapLimit);
  ASSERT_EQ(byCode.count("energy_balance"), 1u);
  EXPECT_EQ(byCode["energy_balance"].value, 2e-3);
  ASSERT_EQ(byCode.count("particles_escaped"), 1u);
  EXPECT_EQ(byCode["particles_escaped"].value, 3.0);
  EXPECT_EQ(byCode["particles_escaped"].message, "3 particles left the cavity");
  ASSERT_EQ(byCode.count("not_precise"), 1u);
  EXPECT_EQ(byCode["not_precise"].value, 0.07);
  EXPECT_EQ(byCode["not_precise"].limit, 0.03);
}

TEST(Claims, NothingRunIsNotRun) {
  for (const ClaimCheck& c : checkClaims({})) {
    EXPECT_EQ(c.verdict, ClaimVerdict::NotRun) << c.number;
    EXPECT_NE(c.evidence.find("needs"), std::string::npos);
  }
}

TEST(Claims, DampingLowersThePeak) {
  ReproductionData data;
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 50e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 5e-3, 2e-3}}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Pass);
  data.studies["fig3a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5e-3, 2e-3}, 0},
                                  {"lead", {}, kFrequencies, {1e-3, 6e-3, 2e-3}}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Fail);  // one figure against it is enough
}

ClaimCheck finding(const ReproductionData& data, int number) {
  for (const ClaimCheck& c : checkClaims(data)) {
    if (c.number == number) return c;
  }
  return {};
}

TEST(Claims, OverlappingIntervalsLeaveAFindingUndecided) {
  ReproductionData data;
  // Damped peak 5.0 mm +-3% against the bare 5.5 mm: separated, PASS.
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5.5e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 5.0e-3, 2e-3}, 200,
                                   0.03}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Pass);
  // +-12%: the damped interval reaches above 5.5 mm, so nothing is shown either way; it
  // takes +-4.8% (0.5 / 10.5) to separate them.
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5.5e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 5.0e-3, 2e-3}, 200,
                                   0.12}});
  const ClaimCheck open = finding(data, 1);
  EXPECT_EQ(open.verdict, ClaimVerdict::Undecided);
  EXPECT_NEAR(open.neededPrecision, 0.5 / 10.5, 1e-12);
  EXPECT_NE(open.evidence.find("+-4.8%"), std::string::npos) << open.evidence;
  // Damped wholly above the bare peak, whatever the intervals: FAIL.
  data.studies["fig5a"] = report({{"no damper", {}, kFrequencies, {1e-3, 5.5e-3, 2e-3}, 0},
                                  {"lambda = 0.092", {}, kFrequencies, {1e-3, 7.0e-3, 2e-3}, 200,
                                   0.05}});
  EXPECT_EQ(verdict(data, 1), ClaimVerdict::Fail);
}

TEST(Claims, LittleInfluenceWithinTheIntervalsPasses) {
  ReproductionData data;
  // Spreads of 15% that the points' +-10% intervals cover: little by any measure.
  data.studies["fig9a"] = report({{"H = 33", {}, kLengths, {5.0e-3, 4.0e-3, 4.5e-3}, 200, 0.1},
                                  {"H = 48", {}, kLengths, {5.75e-3, 4.6e-3, 5.2e-3}, 200, 0.1}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Pass);
  // The same spread with +-1% intervals is surely above 10%: FAIL.
  data.studies["fig9a"] = report({{"H = 33", {}, kLengths, {5.0e-3, 4.0e-3, 4.5e-3}, 200, 0.01},
                                  {"H = 48", {}, kLengths, {5.75e-3, 4.6e-3, 5.2e-3}, 200, 0.01}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Fail);
}

TEST(Claims, ResponseAndOptimumAgainstMassRatio) {
  ReproductionData data;
  const auto curve = [](double lambda, std::vector<double> y) {
    return SyntheticCurve{"lambda", {{"particles.mass_ratio", lambda}}, kLengths, std::move(y)};
  };
  // Listed out of order on purpose: the checks sort by the mass ratio.
  auto a = curve(0.138, {5e-3, 4e-3, 3e-3});
  auto b = curve(0.092, {7e-3, 6e-3, 7e-3});
  auto c = curve(0.115, {6e-3, 5e-3, 5.5e-3});
  a.label = "a", b.label = "b", c.label = "c";
  data.studies["fig7"] = report({a, b, c});
  EXPECT_EQ(verdict(data, 2), ClaimVerdict::Pass);  // ordered at every length
  EXPECT_EQ(verdict(data, 3), ClaimVerdict::Pass);  // optima at 70, 70, 90 mm
  a.y = {8e-3, 4e-3, 9e-3};  // above lambda = 0.115 at 50 and 90 mm, its optimum at 70 mm
  data.studies["fig7"] = report({a, b, c});
  EXPECT_EQ(verdict(data, 2), ClaimVerdict::Fail);
  EXPECT_EQ(verdict(data, 3), ClaimVerdict::Fail);  // optima 70, 70, 70: not up
}

// A study stopped before its first point (a SIGTERM'd reproduce) has curves without points:
// its findings are not run, and judging them throws nothing.
TEST(Claims, CurvesWithoutPointsAreNotRun) {
  ReproductionData data;
  json stopped = {{"points", json::array()}, {"curves", json::array()}};
  for (const char* label : {"lambda = 0.092", "lambda = 0.115"}) {
    stopped["curves"].push_back({{"label", label}, {"curve", label}, {"direction", "up"},
                                 {"x", json::array()}, {"y", json::array()}});
  }
  data.studies["fig7"] = stopped;
  EXPECT_EQ(verdict(data, 2), ClaimVerdict::NotRun);
  EXPECT_EQ(verdict(data, 3), ClaimVerdict::NotRun);
}

TEST(Claims, RadiusMovesTheOptimumAndMattersWhenShort) {
  ReproductionData data;
  const auto curve = [](const char* label, double r, std::vector<double> y) {
    return SyntheticCurve{label, {{"particles.radius", r}}, kLengths, std::move(y)};
  };
  data.studies["fig8"] = report({curve("r = 3", 0.003, {4e-3, 3e-3, 4e-3}),
                                 curve("r = 6.5", 0.0065, {9e-3, 5e-3, 4e-3})});
  EXPECT_EQ(verdict(data, 4), ClaimVerdict::Pass);
  // The optimum moves up, but the radius matters as much at the longest cavity.
  data.studies["fig8"] = report({curve("r = 3", 0.003, {4e-3, 3e-3, 4e-3}),
                                 curve("r = 6.5", 0.0065, {5e-3, 4e-3, 2e-3})});
  EXPECT_EQ(verdict(data, 4), ClaimVerdict::Fail);
}

TEST(Claims, HeightAndWidthMatterLittle) {
  ReproductionData data;
  data.studies["fig9a"] = report({{"H = 33", {}, kLengths, {5.0e-3, 4.0e-3, 4.5e-3}},
                                  {"H = 38", {}, kLengths, {5.2e-3, 4.1e-3, 4.4e-3}},
                                  {"H = 48", {}, kLengths, {4.9e-3, 4.2e-3, 4.6e-3}}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Pass);  // spreads 6%, 5%, 4.4%
  data.studies["fig9b"] = report({{"W = 33", {}, kLengths, {5e-3, 4e-3, 4.5e-3}},
                                  {"W = 48", {}, kLengths, {7e-3, 5e-3, 5.5e-3}}});
  EXPECT_EQ(verdict(data, 5), ClaimVerdict::Fail);  // 33%, 22%, 20%
}

TEST(Claims, AcrylicPeaksAtTheLowestFrequency) {
  ReproductionData data;
  data.studies["fig3a"] = report({{"no damper", {}, kFrequencies, {1e-3, 9e-3, 1e-3}, 0},
                                  {"lead", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {3e-3, 2e-3, 1e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Pass);
  data.studies["fig3a"] = report({{"lead", {}, kFrequencies, {3e-3, 1e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {3e-3, 2e-3, 1e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Fail);  // a tie is not lower
  // A tie with one metal fails it, even when another metal's peak may lie anywhere from 10
  // to 12 Hz (judged against that one alone it would be undecided).
  data.studies["fig3a"] = report({{"lead", {}, kFrequencies, {2.9e-3, 3e-3, 2.9e-3}, 200, 0.05},
                                  {"steel", {}, kFrequencies, {1e-3, 3e-3, 1e-3}},
                                  {"acrylic resin", {{"particles.material", "acrylic"}}, kFrequencies, {1e-3, 3e-3, 1e-3}}});
  EXPECT_EQ(verdict(data, 6), ClaimVerdict::Fail);
}

// Counts at 4 frames a period, the times a rounding off the grid (frames sit on step
// boundaries): the interval comes from the periods' means, not from the frames, which swing
// with the phase. Periods' means 30, 40, 30, 40: lag-1 autocorrelation -0.75, so no
// inflation, and the interval is mean +- t(3) s / 2 with s = 5.77.
// Frames at the given times with the given floor counts.
std::vector<TrajectoryFrame> frames(const std::vector<double>& times,
                                    const std::vector<int>& counts) {
  std::vector<TrajectoryFrame> out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    TrajectoryFrame& f = out.emplace_back();
    f.time = times[i];
    f.floorContacts = counts[i];
  }
  return out;
}

TEST(Claims, FloorCountIsJudgedOverWholePeriods) {
  std::vector<double> times;
  std::vector<int> counts;
  const int pattern[] = {10, 50, 20, 60};  // per period: 10, 50, 10, 50 then 20, 60, 20, 60
  for (int i = 0; i < 17; ++i) {
    times.push_back(0.25 * i + (i % 3 == 1 ? 1e-9 : -1e-9));
    counts.push_back(i == 16 ? 99 : pattern[(i / 4) % 2 * 2 + i % 2]);  // the last: partial
  }
  const FloorCount f = floorCount(frames(times, counts), 1.0, 0.078);
  EXPECT_EQ(f.periods, 4);
  EXPECT_DOUBLE_EQ(f.count.value, 35.0);
  const double s = std::sqrt(4.0 * 25.0 / 3.0);
  const double half = studentTQuantile(0.975, 3) * s / 2.0;
  EXPECT_NEAR(f.count.low, 35.0 - half, 1e-9);
  EXPECT_NEAR(f.count.high, 35.0 + half, 1e-9);
}

// Less than two whole periods, or frames with no spacing: no interval, so no verdict.
TEST(Claims, FloorCountWithoutTwoPeriodsDecidesNothing) {
  const std::vector<double> times = {0.0, 0.25, 0.5, 0.75, 1.0, 1.25};
  const std::vector<int> counts = {10, 50, 10, 50, 20, 60};
  const FloorCount one = floorCount(frames(times, counts), 1.0, 0.078);
  EXPECT_EQ(one.periods, 1);
  EXPECT_DOUBLE_EQ(one.count.value, 30.0);
  EXPECT_FALSE(one.count.exists());
  const std::vector<double> same = {0.5, 0.5, 0.5};
  const std::vector<int> three = {1, 2, 3};
  const FloorCount none = floorCount(frames(same, three), 1.0, 0.058);
  EXPECT_EQ(none.periods, 0);
  ReproductionData data;
  data.floorContacts = {{"fig6a", one}, {"fig6b", none}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Undecided);
}

FloorCount count(double mean, double half) {
  return {Interval{mean, mean - half, mean + half, 0.95, 3.0}, 4, 0.078};
}

TEST(Claims, FloorContactsGrowWithTheLength) {
  ReproductionData data;
  data.floorContacts = {{"fig6a", count(37.0, 2.0)}, {"fig6b", count(31.9, 2.0)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Pass);
  data.floorContacts = {{"fig6a", count(30.0, 0.5)}, {"fig6b", count(31.9, 0.5)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Fail);
  data.floorContacts = {{"fig6a", count(37.0, 4.0)}, {"fig6b", count(31.9, 4.0)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::Undecided);
  data.floorContacts = {{"fig6a", count(30.0, 0.5)}};
  EXPECT_EQ(verdict(data, 7), ClaimVerdict::NotRun);
}

// The page says which warnings a study's points carry, how many of them, with one message.
TEST(ReproductionPage, CountsTheStudysWarningsByCode) {
  ReproductionData data;
  json r = report({{"lambda = 0.092", {}, kFrequencies, {1e-3, 5e-3, 2e-3}}});
  const json precise = json::array();
  const json short_ = json::array({{{"code", "not_precise"}, {"message", "short of +-5%"},
                                     {"value", 0.08}, {"limit", 0.05}}});
  r["points"] = json::array({{{"warnings", short_}}, {{"warnings", precise}}, {{"warnings", short_}}});
  r["study"] = {{"steady_state", {{"precision", 0.05}}}, {"base_case", json::object()},
                {"fidelity", "preview"},
                {"x", {{"key", "excitation.frequency"}, {"values", kFrequencies}}},
                {"curves", json::array({{{"label", "lambda = 0.092"}, {"set", json::object()}}})}};
  data.studies["fig5a"] = r;
  const fs::path dir = fs::temp_directory_path() / ("granudamp-page-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in(writeReproductionPage(dir.string(), data, {}));
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove_all(dir);
  EXPECT_NE(page.find("<b>not_precise</b> on 2 of 3 points, e.g. short of +-5%"), std::string::npos);
}

}  // namespace
}  // namespace granudamp


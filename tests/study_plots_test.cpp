// Every plot that draws error bars (report/study_plots: a frequency response, a peak study's
// two plots, a characterization's maps, a prediction), made from synthetic curves: for every
// point of every curve the script draws its bar from the data's low to its high end (the
// peak study's PNGs also checked pixel by pixel: both caps of every bar where the axes put
// them). And the reproduction page's rule: a curve's label has one colour and marker in
// every figure it is in, the system without damper black.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "curve_series.hpp"
#include "number_format.hpp"
#include "plot_pixels.hpp"
#include "plot_script.hpp"
#include "png_io.hpp"
#include "reproduction_page.hpp"
#include "study_loader.hpp"
#include "study_plots.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;
using granudamp_test::expectBars;
using granudamp_test::PlotScript;
using granudamp_test::readPlotScript;
using granudamp_test::ScriptSeries;

std::string fileText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

StudyPlan paperStudy(const std::string& name) {
  return loadStudy(std::string(GRANUDAMP_CASES) + "/" + name + ".json", {});
}

// A folder of the test's own, removed after.
class StudyPlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granudamp-study-plots-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  PlotScript script(const std::string& stem) const {
    return readPlotScript(fileText(dir_ / (stem + ".gp")));
  }
  fs::path dir_;
};

// Each curve of the plan (its first direction) at its x values: r.m.s. of (3 + 2 c) mm rising
// along x, intervals from 0.2% (far under the marker) to 8% of it, one point failed (no
// value) where `withFailure`, and for a peak study a peak frequency of (10.6 + 0.6 c) Hz in a
// bracket of 0.01 to 0.1 Hz.
std::vector<CurveSeries> syntheticCurves(const StudyPlan& plan, bool withFailure) {
  std::vector<CurveSeries> curves;
  for (int c = 0; c < static_cast<int>(plan.curves.size()); ++c) {
    CurveSeries s;
    s.label = curveLabel(plan, c, plan.directions.front());
    s.curve = plan.curves[c].label;
    s.direction = plan.directions.front();
    s.peaks = plan.kind == StudyKind::PeakOverFrequency;
    s.bare = plan.curves[c].label == "no damper";
    for (std::size_t i = 0; i < plan.xValues.size(); ++i) {
      CurvePoint p;
      p.x = plan.xValues[i];
      p.measured = !(withFailure && i == 3);
      p.converged = !(withFailure && i == 5);
      const double rms = 1e-3 * (3.0 + 2.0 * c) * (1.0 + 0.05 * static_cast<double>(i));
      const double relative = (i % 4 == 0 ? 0.002 : 0.02 * static_cast<double>(i % 4));
      p.rms = Interval{rms, rms * (1.0 - relative), rms * (1.0 + 0.5 * relative), kConfidence, 9.0};
      p.frequency = 10.6 + 0.6 * c;
      p.frequencyLow = p.frequency - 0.01 * static_cast<double>(1 + i % 5);
      p.frequencyHigh = p.frequency + 0.02 * static_cast<double>(1 + i % 3);
      s.points.push_back(p);
    }
    curves.push_back(s);
  }
  return curves;
}

// The plotted ends of a curve's points: x times xScale, and r.m.s. in mm or the peak's bracket
// in Hz; NaN where the point has no value.
struct Ends {
  std::vector<double> x, low, high;
};
Ends rmsEnds(const CurveSeries& c, double xScale) {
  Ends e;
  for (const CurvePoint& p : c.points) {
    e.x.push_back(xScale * p.x);
    e.low.push_back(p.measured ? 1e3 * p.rms.low : NAN);
    e.high.push_back(p.measured ? 1e3 * p.rms.high : NAN);
  }
  return e;
}
Ends frequencyEnds(const CurveSeries& c, double xScale) {
  Ends e;
  for (const CurvePoint& p : c.points) {
    e.x.push_back(xScale * p.x);
    e.low.push_back(p.measured ? p.frequencyLow : NAN);
    e.high.push_back(p.measured ? p.frequencyHigh : NAN);
  }
  return e;
}

void expectCurveBars(const PlotScript& script, const std::string& title, const Ends& ends,
                     const std::string& what) {
  const ScriptSeries* drawn = script.titled(title);
  ASSERT_NE(drawn, nullptr) << what << ": no curve '" << title << "'";
  expectBars(*drawn, ends.x, ends.low, ends.high, what + ", " + title);
}

// Every curve's bar at every point, the failed one without; the closed form of the bare
// system a line without bars.
TEST_F(StudyPlotsTest, FrequencyResponseDrawsEveryCurvesIntervals) {
  const StudyPlan plan = paperStudy("fig5a");
  std::vector<CurveSeries> curves = syntheticCurves(plan, true);
  // Each curve's refined peak, between its grid points, in its colour with its bar.
  for (CurveSeries& c : curves) {
    CurvePoint top = c.points[7];
    top.frequency = top.x = c.points[7].x + 0.1;
    top.rms = Interval{1.1 * top.rms.value, 1.05 * top.rms.value, 1.2 * top.rms.value, kConfidence, 9.0};
    c.refinedPeak = top;
  }
  renderStudyPlots(plan, StudyOutcome{}, curves, dir_.string(), "fig5a", curveStyles({plan}));
  const PlotScript drawn = script("fig5a");
  for (const CurveSeries& c : curves) expectCurveBars(drawn, c.label, rmsEnds(c, 1.0), "fig5a");
  const ScriptSeries* closedForm = drawn.titled("no damper, closed form");
  ASSERT_NE(closedForm, nullptr);
  EXPECT_FALSE(closedForm->bars);
  // The refined peaks follow the curves, in their order: the first names them in the key.
  const ScriptSeries* first = drawn.titled("refined peak (each curve's colour)");
  ASSERT_NE(first, nullptr);
  const std::size_t at = static_cast<std::size_t>(first - drawn.series.data());
  ASSERT_GE(drawn.series.size(), at + curves.size());
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const CurvePoint& p = *curves[k].refinedPeak;
    const ScriptSeries& peak = drawn.series[at + k];
    EXPECT_EQ(peak.colour, drawn.titled(curves[k].label)->colour) << curves[k].label;
    expectBars(peak, {p.frequency}, {1e3 * p.rms.low}, {1e3 * p.rms.high},
               "refined peak of " + curves[k].label);
  }
}

// Both plots of a peak study, script and pixels: every bar's ends the data's, and both caps
// of every bar in the PNG where the axes put them (the narrowest 0.2% of 3 mm, 0.3 pixels).
TEST_F(StudyPlotsTest, PeakStudyDrawsEveryCurvesIntervalsAndTheirCaps) {
  const StudyPlan plan = paperStudy("fig7");
  const std::vector<CurveSeries> curves = syntheticCurves(plan, false);
  const StudyPlots plots =
      renderStudyPlots(plan, StudyOutcome{}, curves, dir_.string(), "fig7", curveStyles({plan}));
  ASSERT_EQ(plots.peakFrequency, "fig7_peak_frequency.png");
  for (const auto& [stem, ends] :
       {std::pair{"fig7", &rmsEnds}, std::pair{"fig7_peak_frequency", &frequencyEnds}}) {
    const PlotScript drawn = script(stem);
    const Image image = readPng((dir_ / (std::string(stem) + ".png")).string());
    for (const CurveSeries& c : curves) {
      expectCurveBars(drawn, c.label, ends(c, 1e3), stem);  // lengths in mm
      granudamp_test::expectCapsDrawn(image, drawn, *drawn.titled(c.label),
                                      stem + (", " + c.label));
      // Inside the axes: a cap beyond them would be cut.
      for (const granudamp_test::ScriptRow& r : drawn.titled(c.label)->rows) {
        EXPECT_TRUE(drawn.yMin < r.low && r.high < drawn.yMax) << stem << ", " << c.label;
        EXPECT_TRUE(drawn.xMin < r.capLeft && r.capRight < drawn.xMax) << stem << ", " << c.label;
      }
    }
  }
}

// A characterization's two maps: each frequency's curve with every level's effective mass
// (over the bed's) and effective damping interval.
TEST_F(StudyPlotsTest, CharacterizationDrawsEveryLevelsIntervals) {
  const StudyPlan plan = paperStudy("characterization");
  StudyOutcome outcome;
  std::map<double, Ends> mass, damping;  // by frequency
  for (const double f : {9.0, 11.5}) {
    for (const double gamma : {0.5, 2.0, 10.0}) {
      StudyPointRecord& r = outcome.points.emplace_back();
      r.frequency = f;
      r.outcome.converged = true;
      DamperResponse& d = r.outcome.damper.emplace();
      d.acceleration = gamma;
      d.bedMass = 0.05;
      const double m = 0.01 * f / gamma, c = 2.0 + gamma;
      d.effectiveMass = Interval{m, 0.9 * m, 1.05 * m, kConfidence, 9.0};
      d.effectiveDamping = Interval{c, c - 0.01, c + 0.3, kConfidence, 9.0};
      for (auto [ends, y, scale] : {std::tuple{&mass[f], d.effectiveMass, 1.0 / d.bedMass},
                                    std::tuple{&damping[f], d.effectiveDamping, 1.0}}) {
        ends->x.push_back(gamma);
        ends->low.push_back(scale * y.low);
        ends->high.push_back(scale * y.high);
      }
    }
  }
  renderStudyPlots(plan, outcome, {}, dir_.string(), "map", curveStyles({plan}));
  for (const auto& [stem, byFrequency] : {std::pair{"map", &mass},
                                          std::pair{"map_effective_damping", &damping}}) {
    const PlotScript drawn = script(stem);
    EXPECT_TRUE(drawn.xLog);
    for (const auto& [f, ends] : *byFrequency) {
      expectCurveBars(drawn, "f = " + formatValue(f, 4) + " Hz", ends, stem);
    }
  }
}

// A prediction beside its coupled study: the coupled points' intervals as bars (a failed
// point without), the predicted lines and band without; each curve's line and points in
// the curve's colour of the study's own plot.
TEST_F(StudyPlotsTest, PredictionDrawsTheCoupledIntervals) {
  const StudyPlan plan = paperStudy("fig5a");
  const std::vector<CurveSeries> coupled = syntheticCurves(plan, true);
  std::vector<CurveSeries> predicted = syntheticCurves(plan, false);
  for (CurveSeries& c : predicted) c.label = c.curve;
  const PlotScript drawn =
      readPlotScript(gnuplotScript(predictionPlot(plan, predicted, coupled), "p.png"));
  const PlotScript study = readPlotScript(
      gnuplotScript(studyPlotSpecs(plan, coupled, curveStyles({plan})).front(), "s.png"));
  for (const CurveSeries& c : coupled) {
    expectCurveBars(drawn, c.curve + " (coupled)", rmsEnds(c, 1.0), "prediction");
    const ScriptSeries* line = drawn.titled(c.curve + " (predicted)");
    ASSERT_NE(line, nullptr) << c.curve;
    EXPECT_FALSE(line->bars);
    EXPECT_EQ(line->colour, study.titled(c.label)->colour) << c.curve;
    EXPECT_EQ(drawn.titled(c.curve + " (coupled)")->colour, study.titled(c.label)->colour);
  }
}

// Every study figure of the page, drawn with the page's styles: a label has one colour and
// marker wherever it is drawn, "no damper" black, and the curves of one figure differ.
TEST(ReproductionPageStyles, ALabelLooksTheSameInEveryFigure) {
  std::vector<StudyPlan> studies;
  for (const PaperFigure& f : paperFigures()) {
    if (f.study) studies.push_back(paperStudy(f.name));
  }
  const CurveStyles styles = curveStyles(studies);
  std::map<std::string, std::pair<std::string, int>> look;  // label -> colour, marker
  std::map<std::string, int> figures;                        // label -> figures it is in
  for (const StudyPlan& plan : studies) {
    for (const PlotSpec& spec : studyPlotSpecs(plan, syntheticCurves(plan, false), styles)) {
      const PlotScript drawn = readPlotScript(gnuplotScript(spec, "figure.png"));
      std::vector<std::pair<std::string, int>> seen;
      for (const CurveSeries& c : syntheticCurves(plan, false)) {
        const ScriptSeries* s = drawn.titled(c.label);
        ASSERT_NE(s, nullptr) << plan.source << ": " << c.label;
        const std::pair<std::string, int> mine{s->colour, s->pointType};
        const auto [it, first] = look.emplace(c.label, mine);
        EXPECT_EQ(it->second, mine) << c.label << " in " << plan.source;
        EXPECT_EQ(std::count(seen.begin(), seen.end(), mine), 0)
            << c.label << " in " << plan.source;
        seen.push_back(mine);
        if (spec.yLabel != "peak frequency [Hz]") ++figures[c.label];
      }
    }
  }
  EXPECT_EQ(look.at("no damper").first, "#000000");
  EXPECT_EQ(figures.at("no damper"), 4);  // Figures 3 and 5
  EXPECT_EQ(figures.at("lambda = 0.092"), 3);  // Figures 5 and 7
  EXPECT_EQ(figures.at("lead"), 2);
  for (const auto& [label, colourAndMarker] : look) {
    if (label == "no damper") continue;
    EXPECT_NE(colourAndMarker.first, "#000000") << label;
  }
}

}  // namespace
}  // namespace granudamp

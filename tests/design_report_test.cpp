// design.json's numbers and the design page (report/design_report, report/design_page): the
// equivalent damping ratio against the oscillator it inverts, the page's intervals named at
// the level the design's study asked for, and its plots' error bars the designs' intervals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "design_page.hpp"
#include "design_report.hpp"
#include "plot_script.hpp"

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

// A design of the cavity length at steady_state.confidence 0.9, evaluated (by hand: no run)
// at three lengths, each its peak found from three points: the best design's interval, the
// evaluations' table and the plot's legend name 90%, never the default's 95%; the objective's
// plot has each design's peak interval as its bar, the response plot each design's points'.
TEST(DesignPage, NamesTheConfidenceTheDesignAskedFor) {
  const fs::path dir = fs::temp_directory_path() / ("granudamp-design-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "design.json";
  std::ofstream(file) << R"({"kind": "design", "base": ")" GRANUDAMP_CASES R"(/table1.json",
    "frequency": {"from": 11.0, "to": 12.0, "step": 0.5, "tolerance": 0.5},
    "variables": {"cavity.length": {"from": 0.03, "to": 0.09}}, "budget": {"points": 9}})";
  const DesignPlan plan = loadDesign(file.string(), {"steady_state.confidence=0.9"});
  DesignOutcome outcome;
  for (const double length : {0.03, 0.06, 0.09}) {
    DesignEvaluation e;
    e.x = {length};
    e.settings = designSettings(plan, e.x);
    const double peak = 1e-3 * (2.0 + 100.0 * std::abs(length - 0.06));
    e.peak.rms = Interval{peak, 0.95 * peak, 1.05 * peak, 0.9, 19.0};
    e.peak.frequency = 11.5;
    for (const double f : {11.0, 11.5, 12.0}) {
      StudyPointRecord& r = e.records.emplace_back();
      r.frequency = f;
      const double rms = f == 11.5 ? peak : 0.8 * peak;
      r.outcome.rms = Interval{rms, 0.95 * rms, 1.05 * rms, 0.9, 19.0};
    }
    e.points = 3;
    outcome.observations.push_back(Observation{e.x, peak, 0.03 * peak});
    outcome.evaluations.push_back(e);
  }
  outcome.best = bestDesign(plan.axes, outcome.observations);
  std::ifstream in(writeDesignPage(plan, outcome, designReportJson(plan, outcome), dir.string()));
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto text = [&dir](const char* name) {
    std::ifstream script(dir / name);
    return std::string((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  };
  const std::string gp = text("objective_length.gp");
  const granudamp_test::PlotScript response = granudamp_test::readPlotScript(text("response.gp"));
  fs::remove_all(dir);
  std::vector<double> lengths, peakLow, peakHigh;
  for (const DesignEvaluation& e : outcome.evaluations) {
    lengths.push_back(e.x[0]);
    peakLow.push_back(1e3 * e.peak.rms.low);
    peakHigh.push_back(1e3 * e.peak.rms.high);
    std::vector<double> f, low, high;  // the records are in increasing frequency
    for (const StudyPointRecord& r : e.records) {
      f.push_back(r.frequency);
      low.push_back(1e3 * r.outcome.rms.low);
      high.push_back(1e3 * r.outcome.rms.high);
    }
    // Its curve: the one through its points (0.03 and 0.09 m have the same).
    const auto drawn = std::find_if(response.series.begin(), response.series.end(),
                                    [&](const granudamp_test::ScriptSeries& s) {
                                      return s.rows.size() == 3 && std::abs(s.rows[1].y - 1e3 *
                                          e.peak.rms.value) <= 1e-9 * s.rows[1].y;
                                    });
    ASSERT_NE(drawn, response.series.end()) << e.x[0];
    granudamp_test::expectBars(*drawn, f, low, high, "response, " + drawn->title);
  }
  EXPECT_EQ(std::count_if(response.series.begin(), response.series.end(),
                          [](const granudamp_test::ScriptSeries& s) { return s.bars; }),
            3);  // every design, the closed form of the bare structure without
  const granudamp_test::PlotScript objective = granudamp_test::readPlotScript(gp);
  ASSERT_NE(objective.titled("evaluations (90% intervals)"), nullptr);
  granudamp_test::expectBars(*objective.titled("evaluations (90% intervals)"), lengths, peakLow,
                             peakHigh, "objective");
  EXPECT_NE(page.find("] (90%), largest at"), std::string::npos) << page;
  EXPECT_NE(page.find("(mm, 90%)"), std::string::npos);
  EXPECT_EQ(page.find("95%"), std::string::npos);
  EXPECT_NE(gp.find("evaluations (90% intervals)"), std::string::npos);
}

}  // namespace
}  // namespace granudamp

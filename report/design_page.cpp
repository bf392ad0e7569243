#include "design_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "file_io.hpp"
#include "html.hpp"
#include "distributions.hpp"
#include "interval.hpp"
#include "number_format.hpp"
#include "output_analysis.hpp"
#include "case_loader.hpp"
#include "plot.hpp"
#include "study_plots.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kRunnersUp = 3;

std::string mm(double metres) { return formatValue(1e3 * metres, 4); }

std::string shortKey(const std::string& key) { return key.substr(key.find('.') + 1); }

// What the design minimizes, as the page names it.
std::string objectiveName(const DesignPlan& plan) {
  return plan.objective == DesignObjective::Peak ? "peak r.m.s." : "r.m.s. over the band";
}

// A design variable's value as the page shows it (a material by its name).
std::string settingText(const json& v) {
  return v.is_string() ? v.get<std::string>() : formatValue(v.get<double>(), 4);
}

std::string designLabel(const DesignPlan& plan, const json& settings) {
  std::string label;
  for (const DesignAxis& a : plan.axes) {
    label += (label.empty() ? "" : ", ") + shortKey(a.key) + " " + settingText(settings[a.key]);
  }
  return label;
}

// The best design first, then the runners-up: the lowest surrogate means among the other
// designs (a design evaluated twice counts once).
std::vector<std::size_t> shownDesigns(const DesignPlan& plan, const DesignOutcome& outcome) {
  const Surrogate s(plan.axes, outcome.observations);
  std::vector<std::size_t> order(outcome.evaluations.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> mean;
  for (const DesignEvaluation& e : outcome.evaluations) mean.push_back(s.predict(e.x).mean);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return mean[a] < mean[b]; });
  std::vector<std::size_t> shown = {outcome.best.index};
  for (const std::size_t k : order) {
    if (shown.size() > kRunnersUp) break;
    const bool seen = std::any_of(shown.begin(), shown.end(), [&](std::size_t j) {
      return outcome.evaluations[j].x == outcome.evaluations[k].x;
    });
    if (!seen) shown.push_back(k);
  }
  return shown;
}

// The level of every design's interval: its study's steady_state.confidence (a plan that names
// none runs at the default).
double designConfidence(const DesignPlan& plan) {
  return plan.resolved.value("/study/steady_state/confidence"_json_pointer, kConfidence);
}

// One design's response around its peak: the peak search's points, by frequency, in mm.
PlotSeries responseSeries(const std::string& label, const DesignEvaluation& e) {
  std::vector<const StudyPointRecord*> points;
  for (const StudyPointRecord& r : e.records) points.push_back(&r);
  std::sort(points.begin(), points.end(), [](const StudyPointRecord* a, const StudyPointRecord* b) {
    return a->frequency < b->frequency;
  });
  PlotSeries s;
  s.label = label;
  for (const StudyPointRecord* r : points) {
    s.x.push_back(r->frequency);
    s.y.push_back(1e3 * r->outcome.rms.value);
    s.yLow.push_back(1e3 * r->outcome.rms.low);
    s.yHigh.push_back(1e3 * r->outcome.rms.high);
    s.converged.push_back(r->outcome.converged);
  }
  return s;
}

// The objective against continuous axis a: every evaluation (whatever its other variables)
// with its interval, and the surrogate through the best design with its band at the same level.
PlotSpec objectivePlot(const DesignPlan& plan, const DesignOutcome& outcome, const json& report,
                       std::size_t a) {
  const DesignAxis& axis = plan.axes[a];
  PlotSpec spec;
  spec.title = objectiveName(plan) + " against " + axis.key;
  spec.xLabel = axis.key;
  spec.yLabel = objectiveName(plan) + " of x (mm)";
  PlotSeries evaluations;
  evaluations.label = "evaluations (" + confidenceLabel(designConfidence(plan)) + " intervals)";
  evaluations.pointsOnly = true;
  for (const DesignEvaluation& e : outcome.evaluations) {
    evaluations.x.push_back(e.x[a]);
    evaluations.y.push_back(1e3 * e.peak.rms.value);
    evaluations.yLow.push_back(1e3 * e.peak.rms.low);
    evaluations.yHigh.push_back(1e3 * e.peak.rms.high);
  }
  const json& along = report["surrogate"][axis.key];
  PlotSeries mean, low, high;
  mean.label = "surrogate, the others at the best design";
  // The surrogate is Gaussian: its band is the normal one (infinite dof) at the intervals'
  // confidence.
  const double confidence = designConfidence(plan);
  const double z = twoSidedQuantile(confidence, INFINITY);
  low.label = "surrogate's " + confidenceLabel(confidence) + " band";
  high.label = "";
  mean.lineOnly = low.lineOnly = high.lineOnly = true;
  low.dashed = high.dashed = true;
  for (std::size_t k = 0; k < along["x"].size(); ++k) {
    const double x = along["x"][k].get<double>();
    const double m = along["mean"][k].get<double>(), sd = along["sd"][k].get<double>();
    for (PlotSeries* s : {&mean, &low, &high}) s->x.push_back(x);
    mean.y.push_back(1e3 * m);
    low.y.push_back(1e3 * (m - z * sd));
    high.y.push_back(1e3 * (m + z * sd));
  }
  spec.series = {evaluations, mean, low, high};
  fitRanges(spec);
  spec.xMin = axis.low;
  spec.xMax = axis.high;
  spec.yMin = 0.0;
  return spec;
}

std::string interval(double low, double high) { return "[" + mm(low) + ", " + mm(high) + "]"; }

std::string pageOpening(const DesignPlan& plan, const DesignOutcome& outcome, const json& report) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>granudamp design: " << escaped(plan.title) << "</title>\n<style>"
       << kPageStyle << "</style>\n</head>\n<body>\n<h1>" << escaped(plan.title) << "</h1>\n";
  html << "<p>" << outcome.evaluations.size() << " designs, " << outcome.points
       << " points of a budget of " << plan.budgetPoints << " (" << outcome.ran
       << " runs simulated now, " << outcome.reused << " read from the cache); stopped: "
       << escaped(report.value("stopped", std::string())) << ".</p>\n";
  return html.str();
}

// The best design with its interval and peak frequency, its equivalent damping, and the
// ranges of each variable the surrogate cannot tell from it.
std::string bestDesignSection(const DesignPlan& plan, const json& best) {
  std::ostringstream html;
  html << "<h2>The best design</h2>\n<p>" << escaped(designLabel(plan, best))
       << ": " << objectiveName(plan) << " " << mm(best["objective"].get<double>()) << " mm "
       << interval(best["objective_ci_low"].get<double>(), best["objective_ci_high"].get<double>())
       << " (" << confidenceLabel(designConfidence(plan)) << "), largest at "
       << formatValue(best["peak_frequency"].get<double>(), 4) << " Hz";
  if (best.contains("equivalent_damping_ratio") && best["equivalent_damping_ratio"].is_number()) {
    html << "; the primary system alone would need a damping ratio of "
         << formatValue(best["equivalent_damping_ratio"].get<double>(), 3)
         << " for the same peak (equivalent viscous damping)";
  }
  html << ".</p>\n<ul>\n";
  for (const auto& [key, range] : best["within_3_percent"].items()) {
    html << "<li>" << escaped(key) << " between " << formatValue(range[0].get<double>(), 4)
         << " and " << formatValue(range[1].get<double>(), 4)
         << " gives " << objectiveName(plan)
         << " within 3% of the best (the surrogate, the others at the best)</li>\n";
  }
  html << "</ul>\n";
  return html.str();
}

// The frequency responses of the best design, the runners-up and the structure without
// damper over the same frequencies (its resonance runs off the top; fitRanges clips it and
// says so).
PlotSpec responsePlot(const DesignPlan& plan, const DesignOutcome& outcome) {
  PlotSpec response;
  response.title = "frequency response: the best design, the runners-up, no damper";
  response.xLabel = "excitation frequency (Hz)";
  response.yLabel = "r.m.s. of x (mm)";
  const std::vector<std::size_t> shown = shownDesigns(plan, outcome);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const DesignEvaluation& e = outcome.evaluations[shown[k]];
    response.series.push_back(
        responseSeries((k == 0 ? "best: " : "") + designLabel(plan, e.settings), e));
  }
  const LoadedCase base = resolveCase(plan.baseCase, plan.source);
  if (base.scene.excitation.mode == ExcitationMode::Base && !response.series.empty()) {
    double fMin = INFINITY, fMax = -INFINITY;
    for (const PlotSeries& s : response.series) {
      fMin = std::min(fMin, s.x.front());
      fMax = std::max(fMax, s.x.back());
    }
    response.series.push_back(bareSeries(base.scene.primary, base.scene.excitation.amplitude,
                                         fMin, fMax, "without damper, closed form"));
  }
  fitRanges(response);
  return response;
}

// The plots drawn into `dir` and shown, the response first, then the objective along each
// continuous variable; a plot gnuplot could not draw is named instead.
std::string plotsSection(const DesignPlan& plan, const DesignOutcome& outcome, const json& report,
                         const std::string& dir) {
  std::ostringstream html;
  std::vector<std::string> problems;
  const auto draw = [&](const PlotSpec& spec, const std::string& stem, const std::string& alt) {
    try {
      renderPlot(spec, dir, stem);
      html << image(stem + ".png", alt) << "\n";
    } catch (const PlotError& e) {
      problems.push_back(e.what());
    }
  };
  draw(responsePlot(plan, outcome), "response",
       "frequency response of the best design, the runners-up and the structure without damper");
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    if (plan.axes[a].discrete()) continue;
    draw(objectivePlot(plan, outcome, report, a), "objective_" + shortKey(plan.axes[a].key),
         objectiveName(plan) + " against " + plan.axes[a].key);
  }
  for (const std::string& p : problems) html << "<p>No plot: " << escaped(p) << "</p>\n";
  return html.str();
}

std::string evaluationsTable(const DesignPlan& plan, const DesignOutcome& outcome) {
  std::ostringstream html;
  html << "<h2>Evaluations</h2>\n<table>\n<tr><th>#</th>";
  for (const DesignAxis& a : plan.axes) html << "<th>" << escaped(a.key) << "</th>";
  html << "<th>" << objectiveName(plan) << " (mm, " << confidenceLabel(designConfidence(plan))
       << ")</th><th>largest at (Hz)</th><th>points</th></tr>\n";
  for (std::size_t k = 0; k < outcome.evaluations.size(); ++k) {
    const DesignEvaluation& e = outcome.evaluations[k];
    html << "<tr><td>" << k + 1 << (k == outcome.best.index ? " (best)" : "") << "</td>";
    for (const DesignAxis& a : plan.axes) html << "<td>" << escaped(settingText(e.settings[a.key])) << "</td>";
    html << "<td>" << mm(e.peak.rms.value) << " " << interval(e.peak.rms.low, e.peak.rms.high)
         << "</td><td>" << formatValue(e.peak.frequency, 4) << "</td><td>" << e.points
         << "</td></tr>\n";
  }
  html << "</table>\n";
  return html.str();
}

}  // namespace

std::string writeDesignPage(const DesignPlan& plan, const DesignOutcome& outcome,
                            const json& report, const std::string& dir) {
  std::string html = pageOpening(plan, outcome, report);
  if (outcome.evaluations.empty()) {
    html += "<p>No design was evaluated.</p>\n";
  } else {
    html += bestDesignSection(plan, report["best"]);
    html += plotsSection(plan, outcome, report, dir);
    html += evaluationsTable(plan, outcome);
  }
  html += "</body>\n</html>\n";
  const std::string path = (fs::path(dir) / "index.html").string();
  writeFileAtomically(path, html);
  return path;
}

}  // namespace granudamp

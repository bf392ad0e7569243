#include "study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "case_loader.hpp"
#include "case_schema.hpp"
#include "steady_state.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Axis {
  std::string label;
  double scale;  // SI value times scale = plotted value
};

// Axis titles with units, in millimetres for lengths.
Axis axisFor(const std::string& key) {
  static const struct {
    const char* key;
    const char* label;
  } names[] = {
      {"excitation.frequency", "f [Hz]"},
      {"cavity.length", "cavity length L [mm]"},
      {"cavity.height", "cavity height H [mm]"},
      {"cavity.width", "cavity width W [mm]"},
      {"particles.radius", "particle radius r [mm]"},
      {"excitation.amplitude", "amplitude a [mm]"},
      {"particles.mass_ratio", "mass ratio lambda"},
  };
  const KeySpec* spec = findKey(key);
  const bool metres = spec && spec->unit == "m";
  for (const auto& n : names) {
    if (key == n.key) return {n.label, metres ? 1e3 : 1.0};
  }
  const std::string unit = spec ? (metres ? "mm" : spec->unit) : "";
  return {key + (unit.empty() || unit == "-" ? "" : " [" + unit + "]"), metres ? 1e3 : 1.0};
}

// The bare curve of a study's curve; none for a prescribed cavity, whose motion is given.
std::optional<PlotSeries> bareCurve(const StudyPlan& plan, const StudyCurve& curve,
                                       double fMin, double fMax) {
  const LoadedCase loaded = resolveCase(pointCase(plan, curve, fMin, fMin), plan.source);
  if (loaded.scene.excitation.mode != ExcitationMode::Base) return std::nullopt;
  return bareSeries(loaded.scene.primary, loaded.scene.excitation.amplitude, fMin, fMax,
                    curve.label + ", closed form");
}

// A curve's r.m.s. (mm) against x, and for a peak study its peak frequency (Hz; the bars
// the search's last bracket, where the maximum lies).
std::pair<PlotSeries, PlotSeries> seriesOf(const CurveSeries& curve, double xScale) {
  PlotSeries s, f;
  s.label = f.label = curve.label;
  for (const CurvePoint& p : curve.points) {
    s.x.push_back(p.x * xScale);
    s.y.push_back(p.measured ? 1e3 * p.rms.value : kNaN);
    s.yLow.push_back(p.measured ? 1e3 * p.rms.low : kNaN);
    s.yHigh.push_back(p.measured ? 1e3 * p.rms.high : kNaN);
    s.converged.push_back(p.converged);
    if (!curve.peaks) continue;
    f.x.push_back(p.x * xScale);
    f.y.push_back(p.measured ? p.frequency : kNaN);
    f.yLow.push_back(p.measured ? p.frequencyLow : kNaN);
    f.yHigh.push_back(p.measured ? p.frequencyHigh : kNaN);
    f.converged.push_back(p.converged);
  }
  s.bare = curve.bare && !curve.peaks;
  return {s, f};
}

// The response plot and, for a peak study, the peak-frequency plot.
std::vector<PlotSpec> studyPlotSpecs(const StudyPlan& plan, const std::vector<CurveSeries>& curves) {
  const Axis xAxis = axisFor(plan.xKey);
  const std::string title = plan.title.empty() ? plan.source : plan.title;
  const bool peak = plan.kind == StudyKind::PeakOverFrequency;
  PlotSpec response;
  response.title = title;
  response.xLabel = xAxis.label;
  response.yLabel = peak ? "peak r.m.s. amplitude [mm]" : "r.m.s. amplitude [mm]";
  PlotSpec frequency = response;
  frequency.yLabel = "peak frequency [Hz]";
  std::vector<PlotSeries> bare;
  for (const CurveSeries& curve : curves) {
    auto [s, f] = seriesOf(curve, xAxis.scale);
    // The closed form once a bare curve, drawn after every simulated one.
    if (s.bare && curve.direction == plan.directions.front()) {
      const auto c = std::find_if(plan.curves.begin(), plan.curves.end(),
                                  [&](const StudyCurve& k) { return k.label == curve.curve; });
      std::optional<PlotSeries> line;
      if (c != plan.curves.end()) line = bareCurve(plan, *c, plan.xValues.front(), plan.xValues.back());
      if (line) bare.push_back(std::move(*line));
    }
    response.series.push_back(std::move(s));
    frequency.series.push_back(std::move(f));
  }
  for (PlotSeries& s : bare) response.series.push_back(std::move(s));
  fitRanges(response);
  std::vector<PlotSpec> specs{response};
  if (peak) {
    fitRanges(frequency);
    // Frequencies sit far from zero: frame them with a margin instead.
    double low = INFINITY, high = -INFINITY;
    for (const PlotSeries& s : frequency.series) {
      for (const double y : s.y) {
        if (std::isfinite(y)) low = std::min(low, y), high = std::max(high, y);
      }
    }
    if (std::isfinite(low)) {
      const double margin = std::max(0.1, 0.15 * (high - low));
      frequency.yMin = low - margin;
      frequency.yMax = high + margin;
    }
    specs.push_back(frequency);
  }
  return specs;
}

}  // namespace

PlotSeries bareSeries(const PrimarySystem& primary, double amplitude, double fMin, double fMax,
                      const std::string& label) {
  PlotSeries s;
  s.label = label;
  s.lineOnly = true;
  s.bare = true;
  constexpr int kSamples = 2001;  // fine enough for the bare resonance's 0.03 Hz half-width
  for (int i = 0; i < kSamples; ++i) {
    const double f = fMin + (fMax - fMin) * i / (kSamples - 1);
    s.x.push_back(f);
    s.y.push_back(1e3 * amplitude * std::abs(bareResponse(primary, f)) / std::sqrt(2.0));
  }
  return s;
}

StudyPlots renderStudyPlots(const StudyPlan& plan, const std::vector<CurveSeries>& curves,
                            const std::string& dir, const std::string& stem) {
  const std::vector<PlotSpec> specs = studyPlotSpecs(plan, curves);
  StudyPlots plots;
  renderPlot(specs[0], dir, stem);
  plots.curves = stem + ".png";
  if (specs.size() > 1) {
    renderPlot(specs[1], dir, stem + "_peak_frequency");
    plots.peakFrequency = stem + "_peak_frequency.png";
  }
  return plots;
}

}  // namespace granudamp

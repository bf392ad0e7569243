#include "study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "case_loader.hpp"
#include "case_schema.hpp"
#include "structure_response.hpp"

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
      {"primary.initial_displacement", "released from x0 [mm]"},
      {"excitation.random.acceleration_psd", "acceleration PSD [m^2 s^-4 / Hz]"},
      {"excitation.random.force_psd", "force PSD [N^2 / Hz]"},
      {"excitation.force_amplitude", "force amplitude F0 [N]"},
  };
  const KeySpec* spec = findKey(key);
  const bool metres = spec && spec->unit == "m";
  for (const auto& n : names) {
    if (key == n.key) return {n.label, metres ? 1e3 : 1.0};
  }
  const std::string unit = spec ? (metres ? "mm" : spec->unit) : "";
  return {key + (unit.empty() || unit == "-" ? "" : " [" + unit + "]"), metres ? 1e3 : 1.0};
}

// A curve's response as plotted: x in mm, or under a force drive the receptance x / F0 in
// mm/N (a length over a force is what a force's frequency response is).
struct ResponseScale {
  double scale = 1e3;  // times the r.m.s. of x (m)
  bool receptance = false;
};
ResponseScale responseScale(const StudyPlan& plan, const StudyCurve& curve) {
  const double x = plan.xValues.front();
  const LoadedCase loaded = resolveCase(pointCase(plan, curve, x, pointFrequency(plan, x)),
                                        plan.source);
  const Excitation& e = loaded.scene.excitation;
  if (e.mode != ExcitationMode::Force || e.signal != SignalKind::Harmonic) return {};
  return {1e3 / e.forceAmplitude, true};
}

// The bare curve of a study's curve (a harmonic base or force drive); none for a prescribed
// cavity, whose motion is given, a random drive or a free decay.
std::optional<PlotSeries> bareCurve(const StudyPlan& plan, const StudyCurve& curve,
                                       double fMin, double fMax) {
  const LoadedCase loaded = resolveCase(pointCase(plan, curve, fMin, fMin), plan.source);
  const Excitation& e = loaded.scene.excitation;
  if (e.signal != SignalKind::Harmonic) return std::nullopt;
  if (e.mode == ExcitationMode::Force) {
    // Receptance per newton: the force's amplitude divides out.
    return bareSeries(loaded.scene.primary, 1.0, fMin, fMax, curve.label + ", closed form",
                      true);
  }
  if (e.mode != ExcitationMode::Base) return std::nullopt;
  return bareSeries(loaded.scene.primary, e.amplitude, fMin, fMax, curve.label + ", closed form");
}

// A curve's r.m.s. (mm) against x, and for a peak study its peak frequency (Hz; the bars
// the search's last bracket, where the maximum lies), both in the label's style.
std::pair<PlotSeries, PlotSeries> seriesOf(const CurveSeries& curve, double xScale,
                                           double yScale, const CurveStyles& styles) {
  PlotSeries s, f;
  s.label = f.label = curve.label;
  const auto style = styles.find(curve.label);
  s.style = f.style = style != styles.end() ? style->second : -1;
  for (const CurvePoint& p : curve.points) {
    s.x.push_back(p.x * xScale);
    s.y.push_back(p.measured ? yScale * p.rms.value : kNaN);
    s.yLow.push_back(p.measured ? yScale * p.rms.low : kNaN);
    s.yHigh.push_back(p.measured ? yScale * p.rms.high : kNaN);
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

}  // namespace

std::vector<PlotSpec> studyPlotSpecs(const StudyPlan& plan, const std::vector<CurveSeries>& curves,
                                     const CurveStyles& styles) {
  const Axis xAxis = axisFor(plan.xKey);
  const std::string title = plan.title.empty() ? plan.source : plan.title;
  const bool peak = plan.kind == StudyKind::PeakOverFrequency;
  PlotSpec response;
  response.title = title;
  response.xLabel = xAxis.label;
  response.yLabel = peak ? "peak r.m.s. amplitude [mm]" : "r.m.s. amplitude [mm]";
  PlotSpec frequency = response;
  frequency.yLabel = "peak frequency [Hz]";
  std::vector<PlotSeries> bare, refinedPeaks;
  for (const CurveSeries& curve : curves) {
    const auto c = std::find_if(plan.curves.begin(), plan.curves.end(),
                                [&](const StudyCurve& k) { return k.label == curve.curve; });
    const ResponseScale y = c != plan.curves.end() ? responseScale(plan, *c) : ResponseScale{};
    if (y.receptance) response.yLabel = "receptance r.m.s. x / F0 [mm/N]";
    auto [s, f] = seriesOf(curve, xAxis.scale, y.scale, styles);
    // The closed form once a bare curve, drawn after every simulated one.
    if (s.bare && curve.direction == plan.directions.front() &&
        plan.kind == StudyKind::FrequencyResponse && c != plan.curves.end()) {
      std::optional<PlotSeries> line =
          bareCurve(plan, *c, plan.xValues.front(), plan.xValues.back());
      if (line) bare.push_back(std::move(*line));
    }
    if (curve.refinedPeak && curve.refinedPeak->measured) {
      // Its refined peak in its colour, the legend's one entry for them all.
      const CurvePoint& p = *curve.refinedPeak;
      PlotSeries top;
      top.label = refinedPeaks.empty() ? "refined peak (each curve's colour)" : "";
      top.style = s.style >= 0 ? s.style : static_cast<int>(response.series.size());
      top.peakMarker = true;
      top.x = {p.frequency * xAxis.scale};
      top.y = {y.scale * p.rms.value};
      top.yLow = {y.scale * p.rms.low};
      top.yHigh = {y.scale * p.rms.high};
      top.bare = s.bare;
      refinedPeaks.push_back(std::move(top));
    }
    response.series.push_back(std::move(s));
    frequency.series.push_back(std::move(f));
  }
  for (PlotSeries& s : refinedPeaks) response.series.push_back(std::move(s));
  for (PlotSeries& s : bare) response.series.push_back(std::move(s));
  fitRanges(response);
  std::vector<PlotSpec> specs{response};
  if (peak) {
    fitRanges(frequency);
    // Frequencies sit far from zero: frame them, their bars' ends too, with a margin instead.
    double low = INFINITY, high = -INFINITY;
    for (const PlotSeries& s : frequency.series) {
      for (const std::vector<double>* ends : {&s.y, &s.yLow, &s.yHigh}) {
        for (const double y : *ends) {
          if (std::isfinite(y)) low = std::min(low, y), high = std::max(high, y);
        }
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

CurveStyles curveStyles(const std::vector<StudyPlan>& studies) {
  CurveStyles styles;
  std::vector<std::vector<std::string>> damped;  // each study's labels with particles
  for (const StudyPlan& plan : studies) {
    std::vector<std::string>& labels = damped.emplace_back();
    const double x = plan.xValues.front();
    for (int c = 0; c < static_cast<int>(plan.curves.size()); ++c) {
      const bool bare = resolveCase(pointCase(plan, plan.curves[c], x, pointFrequency(plan, x)),
                                    plan.source)
                            .derived.particleCount == 0;
      for (const SweepDirection d : plan.directions) {
        if (bare) {
          styles[curveLabel(plan, c, d)] = 0;
        } else {
          labels.push_back(curveLabel(plan, c, d));
        }
      }
    }
  }
  for (const std::vector<std::string>& labels : damped) {
    for (const std::string& label : labels) {
      if (styles.count(label)) continue;
      std::set<int> taken;  // by the labels drawn beside this one
      for (const std::vector<std::string>& beside : damped) {
        if (std::find(beside.begin(), beside.end(), label) == beside.end()) continue;
        for (const std::string& other : beside) {
          if (const auto it = styles.find(other); it != styles.end()) taken.insert(it->second);
        }
      }
      int style = 1;
      while (style < kPlotStyles && taken.count(style)) ++style;
      styles[label] =
          style < kPlotStyles ? style : 1 + static_cast<int>(taken.size()) % (kPlotStyles - 1);
    }
  }
  return styles;
}

PlotSeries bareSeries(const PrimarySystem& primary, double amplitude, double fMin, double fMax,
                      const std::string& label, bool force) {
  PlotSeries s;
  s.label = label;
  s.lineOnly = true;
  s.bare = true;
  constexpr int kSamples = 2001;  // fine enough for the bare resonance's 0.03 Hz half-width
  for (int i = 0; i < kSamples; ++i) {
    const double f = fMin + (fMax - fMin) * i / (kSamples - 1);
    s.x.push_back(f);
    const std::complex<double> h =
        bareTransfer(primary, force ? ExcitationMode::Force : ExcitationMode::Base, f);
    s.y.push_back(1e3 * amplitude * std::abs(h) / std::sqrt(2.0));
  }
  return s;
}

namespace {

// Each decay's damping against amplitude, a curve per point (x value): whether the damping
// at an amplitude depends on where the decay began.
std::optional<PlotSpec> decaySweepSpec(const StudyPlan& plan, const StudyOutcome& outcome) {
  PlotSpec spec;
  spec.title = plan.title.empty() ? plan.source + ": damping against amplitude" : plan.title;
  spec.xLabel = "amplitude (mm)";
  spec.yLabel = "equivalent damping ratio zeta";
  const Axis xAxis = axisFor(plan.xKey);
  for (const StudyPointRecord& r : outcome.points) {
    if (r.outcome.failed() || !r.outcome.decay) continue;
    const DecayAnalysis& d = *r.outcome.decay;
    PlotSeries s;
    s.label = plan.curves[r.curve].label + ", " + xAxis.label + " = " +
              formatValue(r.x * xAxis.scale, 4);
    s.pointsOnly = true;
    for (std::size_t i = 0; i < d.ratioAmplitude.size(); ++i) {
      s.x.push_back(1e3 * d.ratioAmplitude[i]);
      s.y.push_back(d.equivalentDampingRatio[i]);
    }
    if (!s.x.empty()) spec.series.push_back(std::move(s));
  }
  if (spec.series.empty()) return std::nullopt;
  fitRanges(spec);
  return spec;
}

// A characterization's map of one quantity against Gamma (log), a curve per frequency, each
// point with its interval.
PlotSpec damperMapSpec(const StudyPlan& plan, const StudyOutcome& outcome, bool mass) {
  PlotSpec spec;
  spec.title = plan.title.empty() ? plan.source : plan.title;
  spec.xLabel = "cavity acceleration amplitude Gamma = a w^2 / g";
  spec.yLabel = mass ? "effective mass / bed mass" : "effective damping c_eff [N s/m]";
  spec.xLog = true;
  std::vector<double> frequencies;
  for (const StudyPointRecord& r : outcome.points) {
    if (!r.outcome.damper) continue;
    if (std::find(frequencies.begin(), frequencies.end(), r.frequency) == frequencies.end()) {
      frequencies.push_back(r.frequency);
    }
  }
  std::sort(frequencies.begin(), frequencies.end());
  for (const double f : frequencies) {
    std::vector<const PointOutcome*> row;
    for (const StudyPointRecord& r : outcome.points) {
      if (r.frequency == f && r.outcome.damper) row.push_back(&r.outcome);
    }
    std::sort(row.begin(), row.end(), [](const PointOutcome* a, const PointOutcome* b) {
      return a->damper->acceleration < b->damper->acceleration;
    });
    PlotSeries s;
    s.label = "f = " + formatValue(f, 4) + " Hz";
    for (const PointOutcome* o : row) {
      const DamperResponse* d = &*o->damper;
      const Interval& y = mass ? d->effectiveMass : d->effectiveDamping;
      const double scale = mass ? 1.0 / d->bedMass : 1.0;
      s.converged.push_back(o->converged);
      s.x.push_back(d->acceleration);
      s.y.push_back(scale * y.value);
      s.yLow.push_back(scale * y.low);
      s.yHigh.push_back(scale * y.high);
    }
    if (!s.x.empty()) spec.series.push_back(std::move(s));
  }
  fitRanges(spec);
  return spec;
}

}  // namespace

StudyPlots renderStudyPlots(const StudyPlan& plan, const StudyOutcome& outcome,
                            const std::vector<CurveSeries>& curves, const std::string& dir,
                            const std::string& stem, const CurveStyles& styles) {
  StudyPlots plots;
  if (plan.kind == StudyKind::Characterization) {
    renderPlot(damperMapSpec(plan, outcome, true), dir, stem);
    plots.curves = stem + ".png";
    renderPlot(damperMapSpec(plan, outcome, false), dir, stem + "_effective_damping");
    plots.effectiveDamping = stem + "_effective_damping.png";
    return plots;
  }
  const std::vector<PlotSpec> specs = studyPlotSpecs(plan, curves, styles);
  renderPlot(specs[0], dir, stem);
  plots.curves = stem + ".png";
  if (specs.size() > 1) {
    renderPlot(specs[1], dir, stem + "_peak_frequency");
    plots.peakFrequency = stem + "_peak_frequency.png";
  }
  if (const std::optional<PlotSpec> decay = decaySweepSpec(plan, outcome)) {
    renderPlot(*decay, dir, stem + "_decay");
    plots.decay = stem + "_decay.png";
  }
  return plots;
}

PlotSpec predictionPlot(const StudyPlan& plan, const std::vector<CurveSeries>& predicted,
                        const std::vector<CurveSeries>& coupled) {
  PlotSpec spec;
  spec.title = plan.title.empty() ? plan.source : plan.title;
  spec.xLabel = "frequency [Hz]";
  spec.yLabel = "r.m.s. amplitude [mm]";
  const CurveStyles styles = curveStyles({plan});
  // Each curve's points, its line and its band in one colour: the curve's in the study's plot.
  for (const CurveSeries& c : predicted) {
    const auto curve = std::find_if(plan.curves.begin(), plan.curves.end(),
                                    [&](const StudyCurve& k) { return k.label == c.curve; });
    const int style = styles.at(curveLabel(plan, static_cast<int>(curve - plan.curves.begin()),
                                           SweepDirection::Up));
    const auto simulated = std::find_if(coupled.begin(), coupled.end(), [&](const CurveSeries& s) {
      return s.curve == c.curve && s.direction == SweepDirection::Up;
    });
    PlotSeries line, low, high;
    line.label = c.curve + " (predicted)";
    low.label = c.bare ? "" : "(the map's band)";
    line.lineOnly = low.lineOnly = high.lineOnly = low.dashed = high.dashed = true;
    line.bare = low.bare = high.bare = c.bare;
    line.style = low.style = high.style = style;
    for (const CurvePoint& p : c.points) {
      line.x.push_back(p.x);
      line.y.push_back(1e3 * p.rms.value);
      low.x.push_back(p.x);
      low.y.push_back(1e3 * p.rms.low);
      high.x.push_back(p.x);
      high.y.push_back(1e3 * p.rms.high);
    }
    spec.series.push_back(std::move(line));
    if (!c.bare) {
      spec.series.push_back(std::move(low));
      spec.series.push_back(std::move(high));
    }
    // The simulation's points over the lines.
    if (simulated != coupled.end()) {
      PlotSeries s;
      s.label = c.curve + " (coupled)";
      s.pointsOnly = true;
      s.bare = c.bare;
      s.style = style;
      for (const CurvePoint& p : simulated->points) {
        s.x.push_back(p.x);
        s.y.push_back(p.measured ? 1e3 * p.rms.value : NAN);
        s.yLow.push_back(p.measured ? 1e3 * p.rms.low : NAN);
        s.yHigh.push_back(p.measured ? 1e3 * p.rms.high : NAN);
      }
      spec.series.push_back(std::move(s));
    }
  }
  fitRanges(spec);
  return spec;
}

}  // namespace granudamp

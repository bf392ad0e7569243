#include "prediction_service.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "case_document.hpp"
#include "code_version.hpp"
#include "curve_series.hpp"
#include "decay_analysis.hpp"
#include "file_io.hpp"
#include "output_directory.hpp"
#include "prediction.hpp"
#include "study_loader.hpp"
#include "study_plots.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

json pointJson(const StudyPlan& plan, const PredictedPoint& p) {
  json solutions = json::array();
  for (const double a : p.response.amplitudes) solutions.push_back(a / M_SQRT2);
  json point = {{"curve", plan.curves[static_cast<std::size_t>(p.curve)].label},
                {"direction", "up"},
                {"role", "predicted"},
                {"excitation.frequency", p.frequency},
                {"rms_displacement", p.rms},
                {"rms_ci_low", p.rmsLow},
                {"rms_ci_high", p.rmsHigh},
                {"particle_count", p.bare ? 0 : 1},
                {"converged", true}};
  if (p.bare) return point;
  point["solutions"] = solutions;
  point["acceleration"] = p.acceleration;
  point["effective_mass"] = p.damper ? json(p.damper->mass) : json(nullptr);
  point["effective_damping"] = p.damper ? json(p.damper->damping) : json(nullptr);
  return point;
}

std::vector<CurveSeries> predictedSeries(const StudyPlan& plan, const StructurePrediction& pr) {
  std::vector<CurveSeries> all;
  for (const PredictedPoint& p : pr.points) {
    const std::string& name = plan.curves[static_cast<std::size_t>(p.curve)].label;
    if (all.empty() || all.back().curve != name) {
      CurveSeries s;
      s.label = s.curve = name;
      s.bare = p.bare;
      all.push_back(s);
    }
    CurvePoint c;
    c.x = p.frequency;
    c.measured = c.converged = true;
    c.rms = Interval{p.rms, p.rmsLow, p.rmsHigh, kConfidence, p.bare ? 0.0 : INFINITY};
    all.back().points.push_back(c);
  }
  return all;
}

// The curve's maximum: the grid's (its first), refined by the parabola through it and its
// neighbours where both are measured.
DecayPeak refinedPeak(const CurveSeries& s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.points[i].rms.value > s.points[best].rms.value) best = i;
  }
  const CurvePoint& m = s.points[best];
  if (best == 0 || best + 1 >= s.points.size()) return {m.x, m.rms.value};
  const CurvePoint &a = s.points[best - 1], &b = s.points[best + 1];
  if (!a.measured || !b.measured) return {m.x, m.rms.value};
  return parabolaVertex(a.x, a.rms.value, m.x, m.rms.value, b.x, b.rms.value);
}

// Each predicted curve against the coupled study's of the same name, point by point.
json comparisonJson(const std::vector<CurveSeries>& predicted,
                    const std::vector<CurveSeries>& coupled, const std::string& source) {
  json curves = json::array();
  for (const CurveSeries& p : predicted) {
    const auto c = std::find_if(coupled.begin(), coupled.end(), [&](const CurveSeries& s) {
      return s.curve == p.curve && s.direction == SweepDirection::Up;
    });
    if (c == coupled.end()) continue;
    json rows = json::array();
    double worst = 0.0;
    for (const CurvePoint& q : p.points) {
      const auto m = std::find_if(c->points.begin(), c->points.end(), [&](const CurvePoint& k) {
        return std::abs(k.x - q.x) < 1e-9 && k.measured;
      });
      if (m == c->points.end()) continue;
      const double difference = q.rms.value / m->rms.value - 1.0;
      worst = std::max(worst, std::abs(difference));
      rows.push_back({{"frequency", q.x},
                      {"predicted", q.rms.value},
                      {"predicted_low", q.rms.low},
                      {"predicted_high", q.rms.high},
                      {"coupled", m->rms.value},
                      {"coupled_ci_low", m->rms.low},
                      {"coupled_ci_high", m->rms.high},
                      {"relative_difference", difference},
                      {"coupled_ci_rel", m->rms.relativeHalfWidth()}});
    }
    const auto [fp, yp] = refinedPeak(p);
    const auto [fc, yc] = refinedPeak(*c);  // DecayPeak: {time (here Hz), amplitude}
    curves.push_back({{"curve", p.curve},
                      {"points", rows},
                      {"worst_relative_difference", worst},
                      {"predicted_peak_frequency", fp},
                      {"coupled_peak_frequency", fc},
                      {"peak_frequency_difference", fp - fc},
                      {"predicted_peak_rms", yp},
                      {"coupled_peak_rms", yc},
                      {"peak_relative_difference", yp / yc - 1.0}});
  }
  return {{"study", source}, {"curves", curves}};
}

}  // namespace

PredictionRecord predictInto(const std::string& characterizationDir,
                             const std::string& structurePath,
                             const std::vector<std::string>& overrides, const std::string& outDir,
                             const std::string& compareDir) {
  const DamperMap map = readDamperMap(characterizationDir);
  const StudyPlan plan = loadStudy(structurePath, overrides);
  std::vector<CurveSeries> coupled;
  std::string compareSource;
  if (!compareDir.empty()) {
    compareSource = (std::filesystem::path(compareDir) / "report.json").string();
    try {
      coupled = curveSeriesOfReport(readJsonFile(compareSource));
    } catch (const std::exception& e) {
      throw BadInput(compareSource + ": not a study's report to compare with (" + e.what() + ")");
    }
  }
  const StructurePrediction prediction = predictStudy(map, plan);
  prepareOutputDirectory(outDir);
  const std::string stem = std::filesystem::path(plan.source).stem().string();
  const std::vector<CurveSeries> predicted = predictedSeries(plan, prediction);
  PredictionRecord record;
  record.png = stem + ".png";
  json points = json::array();
  for (const PredictedPoint& p : prediction.points) points.push_back(pointJson(plan, p));
  json curves = json::array();
  for (const CurveSeries& s : predicted) {
    json c = curveJson(s);
    c["x_key"] = "excitation.frequency";
    c["png"] = record.png;
    curves.push_back(std::move(c));
  }
  record.report = {{"granudamp_version", GRANUDAMP_CODE_VERSION},
                   {"kind", "prediction"},
                   {"characterization", map.source},
                   {"study_file", plan.source},
                   {"title", plan.title},
                   {"study", plan.resolved},
                   {"summary",
                    {{"points", prediction.points.size()},
                     {"solve_seconds", prediction.seconds},
                     {"skipped_curves", prediction.skippedCurves},
                     {"confidence", kConfidence}}},
                   {"points", points},
                   {"curves", curves}};
  if (!coupled.empty()) record.report["comparison"] = comparisonJson(predicted, coupled, compareSource);
  record.reportPath = (std::filesystem::path(outDir) / "report.json").string();
  writeFileAtomically(record.reportPath, record.report.dump(2) + "\n");
  renderPlot(predictionPlot(plan, predicted, coupled), outDir, stem);
  return record;
}

}  // namespace granudamp

#pragma once
// The PNG curves of a study, drawn the way the paper draws them: r.m.s. amplitude against
// frequency (Figures 3, 5), or the peak r.m.s. against the swept key (Figures 7-9) with a
// second plot of the peak frequency.
#include <map>
#include <string>
#include <vector>

#include "curve_series.hpp"
#include "plot.hpp"
#include "scene.hpp"
#include "study_plan.hpp"
#include "study_runner.hpp"

namespace granudamp {

struct StudyPlots {
  std::string curves;         // STEM.png: every curve
  std::string peakFrequency;  // STEM_peak_frequency.png (peak studies), else empty
  std::string decay;          // STEM_decay.png (sweeps of free decays), else empty
  // A characterization's maps against Gamma, one curve a frequency: STEM.png m_eff / m_bed,
  // STEM_effective_damping.png c_eff.
  std::string effectiveDamping;
};

// The colour and marker of each curve by its legend label (CurveSeries::label), an index of
// the plots' style table (PlotSeries::style): one label looks the same in every plot drawn
// with one CurveStyles (the reproduction page's figures). The curves without particles are
// black (style 0); every other label takes, in the order of `studies` and their curves, the
// first of the other styles that no label of a study it is in has taken (they repeat beyond
// seven curves in a study).
using CurveStyles = std::map<std::string, int>;
CurveStyles curveStyles(const std::vector<StudyPlan>& studies);

// The closed-form r.m.s. (mm) of the bare primary system (eq. (1) without particles) under
// base excitation of `amplitude` (m), over [fMin, fMax] Hz: a line that may run off the top.
// force: the receptance x / F0 per unit `amplitude` (N), not x / a.
PlotSeries bareSeries(const PrimarySystem& primary, double amplitude, double fMin, double fMax,
                      const std::string& label, bool force = false);

// The plots of a study of curves (not a characterization): the response and, for a peak
// study, the peak frequency; each curve in its style of `styles` (a label it lacks: the
// curve's own index).
std::vector<PlotSpec> studyPlotSpecs(const StudyPlan& plan, const std::vector<CurveSeries>& curves,
                                     const CurveStyles& styles);

// Draws them into DIR as STEM.png (and STEM_peak_frequency.png) with their scripts; a sweep of
// free decays also STEM_decay.png, each point's equivalent damping ratio against amplitude.
// Each curve in its style of `styles` (curveStyles of this study and those it is shown with).
StudyPlots renderStudyPlots(const StudyPlan& plan, const StudyOutcome& outcome,
                            const std::vector<CurveSeries>& curves, const std::string& dir,
                            const std::string& stem, const CurveStyles& styles);

// `granudamp predict`'s plot: each predicted curve's line and its band (the map's), and the
// coupled study's points with their intervals where `coupled` has the curve, in the curve's
// style of curveStyles({plan}).
PlotSpec predictionPlot(const StudyPlan& plan, const std::vector<CurveSeries>& predicted,
                        const std::vector<CurveSeries>& coupled);

}  // namespace granudamp

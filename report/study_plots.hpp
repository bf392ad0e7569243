#pragma once
// The PNG curves of a study, drawn the way the paper draws them: r.m.s. amplitude against
// frequency (Figures 3, 5), or the peak r.m.s. against the swept key (Figures 7-9) with a
// second plot of the peak frequency.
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

// The closed-form r.m.s. (mm) of the bare primary system (eq. (1) without particles) under
// base excitation of `amplitude` (m), over [fMin, fMax] Hz: a line that may run off the top.
// force: the receptance x / F0 per unit `amplitude` (N), not x / a.
PlotSeries bareSeries(const PrimarySystem& primary, double amplitude, double fMin, double fMax,
                      const std::string& label, bool force = false);

// Draws them into DIR as STEM.png (and STEM_peak_frequency.png) with their scripts; a sweep of
// free decays also STEM_decay.png, each point's equivalent damping ratio against amplitude.
StudyPlots renderStudyPlots(const StudyPlan& plan, const StudyOutcome& outcome,
                            const std::vector<CurveSeries>& curves, const std::string& dir,
                            const std::string& stem);

}  // namespace granudamp

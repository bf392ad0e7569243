#pragma once
// Study files (JSON) into a plan: the base case, the curves, the x values and, for a peak
// study, the frequency search; every problem reported at once, like case files (the one
// Validator on study_schema), and every point's case resolved before anything runs.
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "steady_state.hpp"

namespace granudamp {

enum class StudyKind {
  FrequencyResponse,  // r.m.s. of x against f, one curve per variant (Figures 3, 5)
  PeakOverFrequency,  // the maximum r.m.s. over f against a swept key (Figures 7, 8, 9)
  Sweep,              // r.m.s. of x against any case key at the base's frequency (a random
                      // drive's PSD level, a free decay's initial displacement, an amplitude)
  Characterization,   // the damper alone on a prescribed cavity: its effective mass and
                      // damping against f, one curve per amplitude or acceleration level
};

// The study's name of a kind (its file's "kind").
const char* studyKindName(StudyKind kind);
// A frequency response, a sweep or a characterization: one point per x value, chained along x.
inline bool sweepsPoints(StudyKind kind) { return kind != StudyKind::PeakOverFrequency; }
// Its x axis is the excitation's frequency.
inline bool sweepsFrequency(StudyKind kind) {
  return kind == StudyKind::FrequencyResponse || kind == StudyKind::Characterization;
}

enum class SweepDirection { Up, Down };

struct StudyCurve {
  std::string label;
  nlohmann::json settings;  // dotted case path -> value (variant and grid values)
  // A characterization's level Gamma = a w^2 / g (0: none): each point's amplitude follows
  // from it and the point's frequency.
  double acceleration = 0.0;
};

struct FrequencySearch {
  std::vector<double> coarse;  // Hz, the first pass, in increasing order
  double tolerance = 0.05;     // Hz, refinement stops when the bracket is this narrow
  // Hz, where the peak is expected (a design search sets it from a neighbouring design): the
  // coarse pass is a window around it (findPeak). NaN: the whole coarse pass.
  double start = NAN;
};

struct StudyPlan {
  std::string source;  // the study file (for messages)
  std::string title;
  StudyKind kind = StudyKind::FrequencyResponse;
  std::string fidelity;        // preset name
  nlohmann::json baseCase;     // the base case document with the preset and `set` applied
  std::vector<StudyCurve> curves;
  std::string xKey;            // dotted case path of the x axis
  std::vector<double> xValues; // increasing
  // Peak studies: the search. Frequency responses: `tolerance` of the refinement of each
  // curve's grid maximum, when refinePeaks (the grid is the coarse pass).
  FrequencySearch frequency;
  bool refinePeaks = false;
  double sweepFrequency = 0.0; // Hz, a sweep's points' excitation.frequency (the base case's)
  bool continuation = true;
  // The fidelity's warning limits (FidelityPreset); none: the run's.
  std::optional<double> energyBalanceLimit, leastStepsPerContact;
  std::vector<SweepDirection> directions;
  SteadyStateSettings steadyState;
  nlohmann::json resolved;     // the study with defaults filled in (validate, report.json)
};

// True when the document is a study (it names a kind) rather than a case.
bool isStudyDocument(const nlohmann::json& document);
// True when a dotted --set path names a study key (fidelity, steady_state.precision, ...)
// rather than a case key.
bool isStudyKey(const std::string& path);

// Reads, applies --set overrides (study keys, or case keys applied to the base case after
// the preset) and validates; throws CaseError listing every problem.
StudyPlan loadStudy(const std::string& path, const std::vector<std::string>& overrides);
StudyPlan resolveStudy(const nlohmann::json& document, const std::string& source,
                       const std::string& directory, const std::vector<std::string>& overrides);

// The frequency of the point at x: x itself (a frequency response), the base's (a sweep), the
// search's first (a peak study).
double pointFrequency(const StudyPlan& plan, double x);

// The case document of one point: base, curve settings, x value and frequency.
nlohmann::json pointCase(const StudyPlan& plan, const StudyCurve& curve, double x,
                         double frequency);

const char* directionName(SweepDirection d);

}  // namespace granudamp

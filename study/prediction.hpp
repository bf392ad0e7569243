#pragma once
// A damper characterized once predicts its structure's steady response (the effective-fields
// method; Yang; Meyer & Seifried 2021): harmonic balance on the fundamental, the bed acting on
// the cavity as F_bed = Z X with Z = m_eff w^2 - i w c_eff (structure_response.hpp), m_eff and
// c_eff read from the characterization's map at the cavity's own acceleration amplitude
// Gamma = A w^2 / g. The amplitude A solves A |1 - G Z(A)| = |X0| (G the cavity's receptance,
// X0 the empty cavity's response); every root in the map's range is a solution.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "interval.hpp"
#include "study_plan.hpp"

namespace granudamp {

struct DamperMapPoint {
  double acceleration = 0.0;  // Gamma
  Interval mass, damping;     // kg, N s/m
};

// A characterization study's map, read back from its report.json.
struct DamperMap {
  std::string source;       // the report's path
  LoadedCase damper;        // the characterization's base case (its cavity and bed)
  double gravity = 9.81;    // m/s^2, of Gamma
  std::vector<double> frequencies;               // Hz, increasing
  std::vector<std::vector<DamperMapPoint>> rows;  // per frequency, by increasing Gamma
};
// Throws CaseError naming the file when it is no characterization's report, or a row has fewer
// than two measured levels.
DamperMap readDamperMap(const std::string& characterizationDir);

// Which end of the intervals a prediction uses: its band is the spread over the four corners.
enum class IntervalEnd { Low, Value, High };
struct DamperValue {
  double mass = 0.0, damping = 0.0;  // kg, N s/m
};
// Linear in log Gamma along the two rows that bracket f, then linear in f; none outside the
// map (f outside its frequencies, Gamma outside either row's levels).
std::optional<DamperValue> damperAt(const DamperMap& map, double frequency, double acceleration,
                                    IntervalEnd massEnd = IntervalEnd::Value,
                                    IntervalEnd dampingEnd = IntervalEnd::Value);
// The Gamma range the map covers at f: the common range of the two bracketing rows.
std::pair<double, double> accelerationRange(const DamperMap& map, double frequency);

struct PredictedResponse {
  std::vector<double> amplitudes;  // m, every cavity amplitude that balances, increasing
  // m, the largest amplitude's band over the intervals' corners (each corner's largest root)
  double low = 0.0, high = 0.0;
  // The balance needs the damper outside the map: the response lies below its smallest Gamma
  // (or above its largest) at this frequency, at about `acceleration`.
  bool outside = false;
  std::string outsideReason;
};
PredictedResponse predictResponse(const DamperMap& map, const PrimarySystem& structure,
                                  const Excitation& excitation);

// Why a case's damper is not the map's ("particles.radius 0.002 against the map's 0.003"); empty:
// the same cavity, bed, contact, gravity and direction.
std::string damperMismatch(const DamperMap& map, const LoadedCase& point);

// A structure study's prediction: every point of its frequency-response curves.
struct PredictedPoint {
  int curve = 0;
  double frequency = 0.0;
  bool bare = false;         // no bed: the closed form
  PredictedResponse response;
  double rms = 0.0, rmsLow = 0.0, rmsHigh = 0.0;  // m, of the cavity's x (largest solution)
  double acceleration = 0.0;                      // Gamma of the cavity at it
  std::optional<DamperValue> damper;              // m_eff, c_eff there
};
struct StructurePrediction {
  std::vector<PredictedPoint> points;
  std::vector<std::string> skippedCurves;  // "label: why" (a damper other than the map's)
  double seconds = 0.0;                    // wall time of the solves
};
// Throws CaseError when the plan is no frequency response, a curve's point needs the map
// outside its range (every such point named), or no curve is predictable.
StructurePrediction predictStudy(const DamperMap& map, const StudyPlan& plan);

}  // namespace granudamp

#pragma once
// What one study point measured, or why it failed: the content of DIR/points/KEY.json, typed.
// JSON only on disk and on the wire between ranks (to_json/from_json); everything else reads
// the fields.
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "interval.hpp"
#include "steady_state.hpp"

namespace granudamp {

// One start's estimate, kept in a pooled point (report.json's start_results).
struct StartSummary {
  int start = 0;  // 0 is the study's own seed; start j runs with particles.seed + j
  Interval rms;  // m; dof: the batches' less one
  int batches = 0;
  bool converged = false;
  double excitedTime = 0.0;  // s
  std::string key;
};

// A characterization point's damper on its prescribed cavity X = a sin(wt) (bed_force.hpp),
// pooled over starts (poolStarts, each interval on its own).
struct DamperResponse {
  double amplitude = 0.0, frequency = 0.0;  // m, Hz
  double acceleration = 0.0;                // Gamma = a w^2 / g (0 without gravity)
  double bedMass = 0.0;                     // kg
  Interval effectiveMass, effectiveDamping;  // kg, N s/m
  Interval power;                           // W, into the bed (power_input)
  Interval harmonicShare;
  double dissipatedPower = 0.0;             // W, the ledger's over the same window
  double forceAmplitude = 0.0;              // N, of the fundamental
  double lossFactor = 0.0;                  // c_eff / (m_eff w)
};

struct PointOutcome {
  std::optional<std::string> error;  // set: the point failed, nothing below is measured
  bool converged = false;            // the precision asked for reached before max_time
  // m, the estimate over the blocks after the warm-up and its confidence interval (dof: the
  // batches' less one, pooled starts' Welch's; read back from JSON, derived again)
  Interval rms;
  double warmupTime = 0.0;           // s of excitation deleted as transient
  int blocksUsed = 0, batches = 0;   // blocks in the estimate; batches of its interval
  bool independentBatches = false;   // the batch means passed the lag-1 test
  bool warmupEnded = false;          // MSER's cut lies before the cap: the transient is over
  bool bandInterval = false;         // a start's interval is its kept blocks' band (bandReached)
  bool rigidStart = false;           // the primary started on the rigid system's steady state
  int starts = 1;                    // independent starts pooled
  bool multistable = false;          // two precise starts' intervals are disjoint
  std::vector<StartSummary> startResults;  // each start, when more than one is pooled
  double maxDisplacement = 0.0;      // m
  double excitedTime = 0.0;          // s of excitation run
  double settleTime = 0.0;           // s of settling before it
  std::array<double, 2> measurementWindow{};  // s, start and end in excitation time
  std::vector<double> blockRms;      // m, each block's r.m.s., in order
  double powerInput = 0.0;           // W
  double energyBalanceError = 0.0;   // relative
  double maxOverlapRatio = 0.0;      // overlap / radius, worst
  int particlesOutside = 0;
  int particleCount = 0;
  double massRatio = 0.0;
  double timeStep = 0.0;             // s
  long steps = 0;                    // settling and excitation
  double wallSeconds = 0.0;
  // Where wallSeconds went (s): placing and settling the bed; the excitation deleted as
  // warm-up; the excitation kept (its blocks make the estimate). The excited part is split by
  // simulated time (a step costs the same in either).
  double settleWallSeconds = 0.0, warmupWallSeconds = 0.0, measuredWallSeconds = 0.0;
  double particleStepsPerSecond = 0.0;
  std::string key;                   // this point's cache key
  std::string continuedFrom;         // the key of the point it started from; empty: fresh
  std::optional<DecayAnalysis> decay;  // a free decay's peaks and damping against amplitude
  std::optional<DamperResponse> damper;  // a characterization's

  bool failed() const { return error.has_value(); }
};

// A finished steady-state run of a point.
PointOutcome measuredOutcome(const SteadyRun& run, const LoadedCase& loaded);
// The starts of one point pooled (output_analysis.hpp's poolRmsStarts): the estimate is the
// root of the mean of their mean squares; times and steps add up, the worst of each check is
// kept, converged only if every start reached its precision. A failed start fails the point.
// One start: itself.
PointOutcome pooledOutcome(const std::vector<PointOutcome>& starts);
// A point that could not be run (an unstable simulation, particles that do not fit).
PointOutcome failedOutcome(std::string error);

void to_json(nlohmann::json& j, const StartSummary& s);
// The interval's confidence is the point's (from_json of PointOutcome sets it).
void from_json(const nlohmann::json& j, StartSummary& s);
// A failed point keeps only error, converged, key and continued_from, as it always has. The
// interval's confidence and dof are written too (rms_ci_confidence, rms_ci_dof): a pooled
// point's dof cannot be derived from the rest. The report leaves them out (kReportOmits).
void to_json(nlohmann::json& j, const PointOutcome& o);
// Throws nlohmann::json::exception when a measured point lacks a field.
void from_json(const nlohmann::json& j, PointOutcome& o);
// The keys of a point's JSON that report.json leaves out: the interval's make-up, which the
// report states once for the study (its confidence) and the point cache needs for pooling.
inline constexpr std::array<const char*, 2> kReportOmits{"rms_ci_confidence", "rms_ci_dof"};

}  // namespace granudamp

#pragma once
// Where a step's time goes. Reading the clock costs about as much as a small stage (some
// 20 ns; ten reads were 15-20% of a 20-sphere step), so one step in every kSampleInterval is
// timed and its stage times, scaled by kSampleInterval, are added: estimates of the totals,
// unbiased while no stage's cost follows the step index modulo kSampleInterval.
#include <chrono>

namespace granudamp {

struct StageTimes {  // s, accumulated estimates
  double cavity = 0.0;        // the primary's first half kick and the cavity's move
  double advance = 0.0;       // the particles' first half kick, drift and rebuild test;
                              // orientations when they are tracked
  double neighbor = 0.0;      // rebuilds and renumbering
  double pairContacts = 0.0;  // particle-particle contacts
  double wallContacts = 0.0;  // particle-wall contacts
  double primary = 0.0;       // the walls' work and the primary's forces
  double checks = 0.0;        // the primary's finite values, the overlaps
  double finish = 0.0;        // each particle's force summed (gravity and its contacts), the
                              // finite check, the second half kicks

  double total() const {
    return cavity + advance + neighbor + pairContacts + wallContacts + primary + checks + finish;
  }
};

class StageTimer {
 public:
  static constexpr long kSampleInterval = 64;  // a power of two

  // Decides whether this step is timed and, if so, starts its clock.
  void beginStep(long step) {
    sampled_ = (step & (kSampleInterval - 1)) == 0;
    if (sampled_) mark_ = Clock::now();
  }
  // Adds the time since the last mark to `stage` (in a timed step).
  void lap(double StageTimes::*stage) {
    if (!sampled_) return;
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - mark_).count();
    times_.*stage += static_cast<double>(kSampleInterval) * seconds;
    mark_ = now;
  }
  void endStep(double StageTimes::*stage) {
    lap(stage);
    sampled_ = false;
  }
  const StageTimes& times() const { return times_; }

 private:
  using Clock = std::chrono::steady_clock;
  StageTimes times_;
  Clock::time_point mark_;
  bool sampled_ = false;
};

}  // namespace granudamp

#pragma once
// Free-decay analysis of the primary: released from a displacement, it swings with a falling
// amplitude. A tracker fed every step finds each cycle's maximum of x and the bed's motion
// relative to the cavity over each cycle, in O(1) time and state a step (a decay of 3 s at
// 2e-6 s steps is 1.5 million steps); analyzeDecay turns them into the equivalent damping
// ratio against amplitude (logarithmic decrement) and the amplitude at which the bed sticks.
#include <vector>

#include "state_bytes.hpp"

namespace granudamp {

struct DecayPeak {
  double time = 0.0;       // s
  double amplitude = 0.0;  // m, the maximum of x about the static equilibrium
};

// The vertex of the parabola through three samples whose middle one is the largest (any
// series' maximum refined, a decay's peak among them), in Newton's form about the first two
// (x1 > x0 and x1 >= x2 make the curvature negative).
DecayPeak parabolaVertex(double t0, double x0, double t1, double x1, double t2, double x2);

struct DecaySettings {
  // A lobe of x > 0 begins when x rises past +fraction x the last lobe's maximum (|x| of the
  // first sample before any lobe) and ends when it falls past -fraction x its own maximum:
  // the gap of 2 x fraction x amplitude ignores jitter smaller than fraction x amplitude
  // (impacts on the cavity), and a maximum is still found while it is above fraction x the
  // last (viscous zeta up to 0.2 at 0.25).
  double hysteresisFraction = 0.25;
  // A maximum below this fraction of the first peak ends the decay: there the hysteresis's
  // gap has shrunk to the size of the jitter, which would otherwise be counted as cycles.
  double floorFraction = 1e-3;
  // A cycle longer or shorter than the last one by more than this fraction, or a lobe shorter
  // than a quarter of the last cycle, ends the decay: once the amplitude falls to the jitter's
  // size, the jitter flips the hysteresis near a zero crossing and makes short lobes a quarter
  // cycle or less from a true maximum (a true lobe lasts over half a cycle), while the bed,
  // sticking or sliding, moves the period by sqrt(1 + its mass ratio) at most (10% at 0.2).
  double periodTolerance = 0.2;
};

// Why the tracker stopped reporting peaks (it ignores samples after it stopped).
enum class DecayEnd { Running, BelowFloor, ErraticCycle };

// Finds the maxima of x, one per cycle: the largest sample of each lobe of x > 0 (between an
// upward and the next downward crossing, DecaySettings's hysteresis), refined by the vertex of
// the parabola through it and its two neighbours. The lobe the first sample lies in is not
// reported: its maximum may be the release itself, at a velocity the tracker does not know
// (a released oscillator's true maximum may lie before it), so the first peak is the first
// maximum after the release. Per cycle between successive peaks: the r.m.s. over time of the
// bed's relative speed, and the cavity's velocity amplitude (the largest |dx/dt| between
// samples).
//
// Jitter of amplitude n raises each maximum by up to n, so the ratio of successive maxima errs
// by about n / A: the damping ratios hold to 1% where the jitter is under 0.4% of the
// amplitude (tests/unit_decay.cpp).
class DecayTracker {
 public:
  explicit DecayTracker(DecaySettings settings = {});

  // t in s, increasing; x in m about the static equilibrium; bedRelativeSpeed: |mean bed
  // velocity - cavity velocity| in m/s, 0 without a bed.
  void add(double t, double x, double bedRelativeSpeed);

  const std::vector<DecayPeak>& peaks() const { return peaks_; }
  // One per pair of successive peaks, the cycle from peak i to peak i + 1.
  const std::vector<double>& cycleRelativeSpeed() const { return cycleRelativeSpeed_; }  // m/s
  const std::vector<double>& cycleVelocityAmplitude() const {  // m/s
    return cycleVelocityAmplitude_;
  }
  DecayEnd end() const { return end_; }

  // The whole tracker, settings included, for checkpoints: a loaded tracker continues with the
  // bits of one never saved.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  struct Sample {
    double t = 0.0, x = 0.0;
  };
  // Running sums over a stretch of samples: sum of speed^2 dt, sum of dt, max |dx/dt|.
  struct CycleSums {
    double squareTime = 0.0, time = 0.0, maxCavitySpeed = 0.0;
    void add(const CycleSums& later);
  };
  void start(const Sample& sample);
  void followLobe(const Sample& sample);
  void closeLobe(double closingTime);
  bool endsDecay(const DecayPeak& candidate, double lobeDuration);

  DecaySettings settings_;
  bool started_ = false;
  bool high_ = false;  // inside a lobe of x > 0
  Sample previous_;
  // The lobe's largest sample and its neighbours; after the lobe, its maximum is the
  // hysteresis's reference until the next lobe begins.
  Sample lobeMax_, left_, right_;
  double lobeBegin_ = 0.0;  // s
  bool lobeCounts_ = false;  // the lobe began after the first sample
  bool hasRight_ = false;
  // The cycle in progress: from the last peak's sample to the lobe's largest sample, and from
  // there to now (which begins the next cycle when that largest sample becomes a peak).
  CycleSums beforeMax_, afterMax_;
  DecayEnd end_ = DecayEnd::Running;
  std::vector<DecayPeak> peaks_;
  std::vector<double> cycleRelativeSpeed_, cycleVelocityAmplitude_;
};

// The equivalent viscous damping ratio of a decay from amplitude a1 to a2 over `cycles`
// cycles: zeta = delta / sqrt(4 pi^2 + delta^2), delta = ln(a1 / a2) / cycles (exact for a
// linear oscillator, whose successive maxima fall by exp(2 pi zeta / sqrt(1 - zeta^2))).
// a1, a2 > 0.
double logDecrementDampingRatio(double a1, double a2, int cycles = 1);

struct DecayAnalysis {
  std::vector<double> peakTime, peakAmplitude;  // s, m: every peak
  // One per pair of successive peaks i, i + 1:
  std::vector<double> ratioAmplitude;           // m, sqrt(A_i A_i+1)
  std::vector<double> equivalentDampingRatio;   // logDecrementDampingRatio(A_i, A_i+1)
  std::vector<double> dampedFrequency;          // Hz, 1 / (t_i+1 - t_i)
  std::vector<double> cycleRelativeSpeed;       // m/s, the bed's r.m.s. relative speed
  std::vector<double> cycleVelocityAmplitude;   // m/s, the cavity's
  // m: the peak that begins the first cycle from which on every cycle's relative speed is
  // under stickFraction x its velocity amplitude: the largest amplitude at which the bed moves
  // with the cavity for the rest of the decay (the threshold lies between it and the peak
  // before). The first peak when the bed stuck throughout. NaN when the last cycle moved, no
  // cycle was completed, or there is no bed (every cycle's relative speed exactly 0).
  double stickAmplitude = 0.0;
  DecayEnd end = DecayEnd::Running;
};
DecayAnalysis analyzeDecay(const DecayTracker& tracker, double stickFraction = 0.05);

}  // namespace granudamp

#pragma once
// The drive's signal s(t), which the excitation mode applies as the support's motion u, the
// cavity's motion X or the force F on the primary: a sin(wt), or a random signal.
#include <cmath>
#include <memory>

#include "scene.hpp"

namespace granudamp {

class RandomSignal;

class DriveSignal {
 public:
  DriveSignal() = default;  // zero: a free decay, or the settling's held cavity
  DriveSignal(double amplitude, double omega) : amplitude_(amplitude), omega_(omega) {}
  explicit DriveSignal(std::shared_ptr<const RandomSignal> random);

  double at(double t) const { return random_ ? randomAt(t) : amplitude_ * std::sin(omega_ * t); }
  double rate(double t) const {
    return random_ ? randomRate(t) : amplitude_ * omega_ * std::cos(omega_ * t);
  }

 private:
  double randomAt(double t) const;
  double randomRate(double t) const;

  double amplitude_ = 0.0;  // a (m) or F0 (N)
  double omega_ = 0.0;      // rad/s
  std::shared_ptr<const RandomSignal> random_;  // shared by the copies: it is a table
};

// s: the period of a random signal for runs of up to `excitedTime` s: the smallest power of
// two seconds that holds it, so that the signal never repeats within a run and its grid
// (a power of two samples) divides it exactly.
double randomSignalPeriod(double excitedTime);
// s: the synthesis grid's step for a signal of `period` up to `fHigh` (drive_signal.cpp).
double synthesisInterval(double period, double fHigh);

// How many times a random drive's spectrum quantity is integrated into its signal: a force is
// its own signal (0), a motion's band is of its acceleration (2).
inline int randomIntegrations(ExcitationMode mode) { return mode == ExcitationMode::Force ? 0 : 2; }

// The scene's signal: the harmonic one of its amplitude (a length, or the force's F0), the
// random one of its band (of the acceleration for a motion, of the force itself), or none.
DriveSignal driveSignal(const Excitation& excitation);

}  // namespace granudamp

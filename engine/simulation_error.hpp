#pragma once
// An unstable or unphysical state stops the run with a diagnosis a person can act on.
#include <stdexcept>
#include <string>

namespace granudamp {

// What would let the run go on, in numbers (Diagnosis::advice words it).
struct Remedy {
  enum class Kind {
    CheckInputs,   // a non-finite value: the step is far too large or an input is degenerate
    ShortenStep,   // the step is longer than the impact's contact time / 50: use maxStep
    SoftContacts,  // the step resolves the impact: the contacts are too soft for the motion
  };
  Kind kind = Kind::CheckInputs;
  double impactSpeed = 0.0;   // m/s, the approach speed that makes the overlap
  double contactTime = 0.0;   // s, that impact's Hertz contact time
  double timeStep = 0.0;      // s, the run's
  double maxStep = 0.0;       // s, contact time / 50
  double overlapLimit = 0.0;  // the largest overlap / radius allowed
};

struct Diagnosis {
  std::string stage;       // phase and step stage where the problem was seen
  long step = 0;           // global step index (settling counts from 0)
  double time = 0.0;       // s, since the start of that phase
  std::string where;       // "particle 12", "contact 12-40", "contact 12-floor (y = 0)", "primary"
  std::string quantity;    // what was out of range
  double value = 0.0;
  std::string advice;      // the remedy in words, naming the settings as the scene names them
  Remedy remedy;
};

class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(Diagnosis d);
  const Diagnosis& diagnosis() const { return diagnosis_; }

 private:
  Diagnosis diagnosis_;
};

}  // namespace granudamp

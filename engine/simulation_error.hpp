#pragma once
// An unstable or unphysical state stops the run with a diagnosis a person can act on.
#include <stdexcept>
#include <string>

namespace granudamp {

struct Diagnosis {
  std::string stage;       // phase and step stage where the problem was seen
  long step = 0;           // global step index (settling counts from 0)
  double time = 0.0;       // s, since the start of that phase
  std::string where;       // "particle 12", "contact 12-40", "contact 12-floor", "primary"
  std::string quantity;    // what was out of range
  double value = 0.0;
  std::string advice;      // the setting that would work
};

class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(Diagnosis d);
  const Diagnosis& diagnosis() const { return diagnosis_; }

 private:
  Diagnosis diagnosis_;
};

}  // namespace granudamp

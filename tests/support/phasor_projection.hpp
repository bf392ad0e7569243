#pragma once
// The complex amplitude of a series sampled at times t over whole periods of w: z with
// y = Im(z e^(iwt)), from its projections on sin and cos (the steady state of a linear drive
// against its closed form).
#include <cmath>
#include <complex>

namespace granudamp::testing {

class PhasorProjection {
 public:
  explicit PhasorProjection(double omega) : omega_(omega) {}
  void add(double t, double y) {
    sinSum_ += y * std::sin(omega_ * t);
    cosSum_ += y * std::cos(omega_ * t);
    ++samples_;
  }
  std::complex<double> phasor() const {
    return 2.0 / static_cast<double>(samples_) * std::complex<double>(sinSum_, cosSum_);
  }

 private:
  double omega_, sinSum_ = 0.0, cosSum_ = 0.0;
  long samples_ = 0;
};

}  // namespace granudamp::testing

// design.json's numbers (report/design_report): the equivalent damping ratio against the
// oscillator it inverts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "design_report.hpp"

namespace granudamp {
namespace {

// The equivalent damping ratio inverts the base-excited oscillator's resonance peak: peaks
// found by scanning |X/U| over frequency (independent of the closed-form peak it inverts)
// give back the damping ratios they were made with, and a peak below the support's own
// r.m.s. has none.
TEST(EquivalentDamping, InvertsTheBaseExcitedOscillatorsPeak) {
  const double amplitude = 1e-3;
  for (const double zeta : {0.0027, 0.02, 0.1, 0.4}) {
    double peak = 0.0;
    for (int k = 1; k <= 2'000'000; ++k) {
      const double r = 2.0 * k / 2'000'000.0, d = 2.0 * zeta * r;
      peak = std::max(peak, std::sqrt((1.0 + d * d) / ((1.0 - r * r) * (1.0 - r * r) + d * d)));
    }
    const double rms = amplitude * peak / std::sqrt(2.0);
    EXPECT_NEAR(equivalentDampingRatio(rms, amplitude), zeta, 1e-4 * zeta) << zeta;
  }
  EXPECT_TRUE(std::isnan(equivalentDampingRatio(0.5 * amplitude / std::sqrt(2.0), amplitude)));
}

}  // namespace
}  // namespace granudamp

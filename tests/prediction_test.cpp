// The prediction's harmonic balance (study/prediction.hpp) on maps made in code: a map that
// says the bed is rigid, or a constant dashpot, must give the linear closed forms with that
// impedance (structure_response.hpp, checked by hand below); the map is read linearly in
// log Gamma and in f; nothing is extrapolated.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "prediction.hpp"

namespace granudamp {
namespace {

constexpr double kBedMass = 0.027;

// Rows at 9-14 Hz at the levels, m_eff and c_eff from `mass(gamma, f)` and `damping`.
template <class Mass, class Damping>
DamperMap syntheticMap(Mass mass, Damping damping,
                       std::vector<double> levels = {0.1, 1.0, 10.0, 100.0}) {
  DamperMap map;
  map.source = "synthetic";
  map.gravity = 9.81;
  for (const double f : {9.0, 11.5, 14.0}) {
    map.frequencies.push_back(f);
    auto& row = map.rows.emplace_back();
    for (const double gamma : levels) {
      const double m = mass(gamma, f), c = damping(gamma, f);
      row.push_back({gamma, Interval{m, 0.98 * m, 1.02 * m, kConfidence, 10.0},
                     Interval{c, 0.9 * c, 1.1 * c, kConfidence, 10.0}});
    }
  }
  return map;
}

Excitation baseDrive(double frequency) {
  Excitation e;
  e.mode = ExcitationMode::Base;
  e.amplitude = 1e-3;
  e.frequency = frequency;
  return e;
}

// Eq. (1) with the bed's mass on M and a dashpot c0 beside c: x / a, written out.
double closedFormAmplitude(const PrimarySystem& p, double bed, double c0, double f, double a) {
  const double w = 2.0 * M_PI * f;
  return a * std::abs(std::complex<double>(p.stiffness, p.damping * w) /
                      std::complex<double>(p.stiffness - (p.mass + bed) * w * w,
                                           (p.damping + c0) * w));
}

TEST(Prediction, RigidBedMapGivesTheRigidSystem) {
  const DamperMap map = syntheticMap([](double, double) { return kBedMass; },
                                     [](double, double) { return 0.0; });
  PrimarySystem structure;
  for (const double f : {9.0, 10.0, 11.0, 13.5}) {
    const PredictedResponse r = predictResponse(map, structure, baseDrive(f));
    ASSERT_FALSE(r.outside) << r.outsideReason;
    ASSERT_EQ(r.amplitudes.size(), 1u);
    EXPECT_NEAR(r.amplitudes[0] / closedFormAmplitude(structure, kBedMass, 0.0, f, 1e-3), 1.0,
                1e-9);
  }
}

TEST(Prediction, ConstantDashpotMapGivesTheDampedSystemAndItsBand) {
  const double c0 = 0.5;
  const DamperMap map = syntheticMap([](double, double) { return kBedMass; },
                                     [=](double, double) { return c0; });
  PrimarySystem structure;
  const double f = 11.2;
  const PredictedResponse r = predictResponse(map, structure, baseDrive(f));
  ASSERT_EQ(r.amplitudes.size(), 1u);
  EXPECT_NEAR(r.amplitudes[0] / closedFormAmplitude(structure, kBedMass, c0, f, 1e-3), 1.0, 1e-9);
  // The band is the spread over the intervals' four corners.
  double low = INFINITY, high = 0.0;
  for (const double m : {0.98 * kBedMass, 1.02 * kBedMass}) {
    for (const double c : {0.9 * c0, 1.1 * c0}) {
      low = std::min(low, closedFormAmplitude(structure, m, c, f, 1e-3));
      high = std::max(high, closedFormAmplitude(structure, m, c, f, 1e-3));
    }
  }
  EXPECT_NEAR(r.low / low, 1.0, 1e-9);
  EXPECT_NEAR(r.high / high, 1.0, 1e-9);
}

TEST(Prediction, MapIsReadLinearlyInLogGammaAndInFrequency) {
  const DamperMap map =
      syntheticMap([](double gamma, double f) { return 0.01 + 0.002 * std::log10(gamma) + 0.001 * f; },
                   [](double gamma, double) { return std::log10(gamma) + 1.0; });
  // Gamma 2, off the middle of [1, 10] in log: reversed weights would not pass.
  const auto d = damperAt(map, 10.25, 2.0);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->mass, 0.01 + 0.002 * std::log10(2.0) + 0.01025, 1e-12);
  EXPECT_NEAR(d->damping, std::log10(2.0) + 1.0, 1e-12);
  const auto high = damperAt(map, 10.25, 2.0, IntervalEnd::High, IntervalEnd::Low);
  EXPECT_NEAR(high->mass, 1.02 * d->mass, 1e-12);
  EXPECT_NEAR(high->damping, 0.9 * d->damping, 1e-12);
  EXPECT_FALSE(damperAt(map, 8.9, 1.0).has_value());
  EXPECT_FALSE(damperAt(map, 10.0, 0.09).has_value());
  EXPECT_FALSE(damperAt(map, 10.0, 101.0).has_value());
}

TEST(Prediction, ResponseOutsideTheMapIsSaidNotExtrapolated) {
  const DamperMap map = syntheticMap([](double, double) { return kBedMass; },
                                     [](double, double) { return 0.0; });
  PrimarySystem structure;
  Excitation tiny = baseDrive(9.0);
  tiny.amplitude = 1e-6;  // the cavity's Gamma some 1e-3, below the map's 0.1
  const PredictedResponse below = predictResponse(map, structure, tiny);
  EXPECT_TRUE(below.outside);
  EXPECT_NE(below.outsideReason.find("below the map's smallest Gamma"), std::string::npos);
  const PredictedResponse off = predictResponse(map, structure, baseDrive(15.0));
  EXPECT_TRUE(off.outside);
  EXPECT_NE(off.outsideReason.find("outside the map's"), std::string::npos);
}

// A bed that lets go of the cavity between Gamma 1 and 3 (m_eff from m_bed to 0, linear in
// log Gamma): just below the bare resonance the light system's response is large and the heavy
// one's small, so the balance folds: three amplitudes at 11.6 Hz for a = 0.1 mm (Gamma 0.89,
// 1.233 and 2.676 by an independent bisection), each balancing the closed form at its m_eff.
TEST(Prediction, AFoldedBalanceReportsEverySolution) {
  const DamperMap map = syntheticMap(
      [](double gamma, double) { return gamma <= 1.0 ? kBedMass : 0.0; },
      [](double, double) { return 0.0; }, {0.1, 1.0, 3.0, 100.0});
  PrimarySystem structure;
  Excitation drive = baseDrive(11.6);
  drive.amplitude = 1e-4;
  const PredictedResponse r = predictResponse(map, structure, drive);
  ASSERT_EQ(r.amplitudes.size(), 3u);
  const double w = 2.0 * M_PI * 11.6;
  const std::vector<double> expected{0.88945, 1.23270, 2.67618};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.amplitudes[i] * w * w / 9.81, expected[i], 1e-4);
    const double m = damperAt(map, 11.6, r.amplitudes[i] * w * w / 9.81)->mass;
    EXPECT_NEAR(r.amplitudes[i] / closedFormAmplitude(structure, m, 0.0, 11.6, 1e-4), 1.0, 1e-6);
  }
}

}  // namespace
}  // namespace granudamp

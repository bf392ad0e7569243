// study/point_outcome: a point's starts pooled into one outcome (multistable, spanned, agreeing).
#include <gtest/gtest.h>

#include <cmath>

#include "point_outcome.hpp"

namespace granudamp {
namespace {

PointOutcome start(double rms, double relative, bool converged) {
  PointOutcome o;
  o.rms = Interval{rms, rms * (1.0 - relative), rms * (1.0 + relative), 0.95, 19.0};
  o.batches = 20;
  o.blocksUsed = 40;
  o.converged = converged;
  o.excitedTime = 2.0;
  o.wallSeconds = 3.0;
  return o;
}

TEST(PooledOutcome, TwoPreciseStartsThatDisagreeAreMultistable) {
  // Both sweep directions at 11.25 Hz: 5.92 against 4.56 mm, each +-3%.
  const PointOutcome p = pooledOutcome({start(5.92e-3, 0.03, true), start(4.56e-3, 0.03, true)});
  EXPECT_TRUE(p.multistable);
  EXPECT_EQ(p.starts, 2);
  EXPECT_NEAR(p.rms.low, 4.56e-3 * 0.97, 1e-15);  // the interval spans both starts'
  EXPECT_NEAR(p.rms.high, 5.92e-3 * 1.03, 1e-15);
  EXPECT_EQ(p.excitedTime, 4.0);
  EXPECT_EQ(p.wallSeconds, 6.0);
  ASSERT_EQ(p.startResults.size(), 2u);
  EXPECT_EQ(p.startResults[1].rms.value, 4.56e-3);
  // Still in their transient, they may disagree for that alone: spanned, not flagged.
  const PointOutcome young =
      pooledOutcome({start(5.92e-3, 0.03, false), start(4.56e-3, 0.03, true)});
  EXPECT_FALSE(young.multistable);
  EXPECT_FALSE(young.converged);
  EXPECT_NEAR(young.rms.high, 5.92e-3 * 1.03, 1e-15);
  // Agreeing starts: one estimate, a narrower interval than either.
  const PointOutcome agree =
      pooledOutcome({start(5.00e-3, 0.04, true), start(5.10e-3, 0.04, true)});
  EXPECT_FALSE(agree.multistable);
  // The root of the mean of the mean squares, not the mean of the roots (5.05e-3).
  EXPECT_NEAR(agree.rms.value, std::sqrt(0.5 * (5.00e-3 * 5.00e-3 + 5.10e-3 * 5.10e-3)), 1e-15);
  EXPECT_LT(agree.rms.relativeHalfWidth(), 0.04);
  EXPECT_TRUE(agree.converged);
}

// A characterization's starts: each of m_eff, c_eff, the power and the harmonics' share pooled
// on its own (the mean of the starts, poolStarts' interval), power_input the pooled power; the
// point file keeps them all and reads them back.
TEST(PooledOutcome, DamperStartsArePooledQuantityByQuantityAndRoundTrip) {
  const auto damperStart = [](double mass, double damping, double power) {
    PointOutcome o = start(1e-3, 0.01, true);
    o.damper = DamperResponse{1e-3, 11.5, 0.53, 0.027,
                              Interval{mass, 0.99 * mass, 1.01 * mass, 0.95, 19.0},
                              Interval{damping, 0.95 * damping, 1.05 * damping, 0.95, 19.0},
                              Interval{power, 0.95 * power, 1.05 * power, 0.95, 19.0},
                              Interval{0.5, 0.45, 0.55, 0.95, 19.0}, power, 0.1, 0.0};
    o.powerInput = power;
    return o;
  };
  PointOutcome p =
      pooledOutcome({damperStart(0.020, 0.60, 0.040), damperStart(0.021, 0.62, 0.042)});
  ASSERT_TRUE(p.damper.has_value());
  EXPECT_NEAR(p.damper->effectiveMass.value, 0.0205, 1e-15);
  EXPECT_NEAR(p.damper->effectiveDamping.value, 0.61, 1e-15);
  EXPECT_NEAR(p.damper->power.value, 0.041, 1e-15);
  EXPECT_NEAR(p.powerInput, 0.041, 1e-15);
  EXPECT_LT(p.damper->effectiveDamping.low, 0.61);
  EXPECT_GT(p.damper->effectiveDamping.high, 0.61);
  EXPECT_NEAR(p.damper->lossFactor, 0.61 / (0.0205 * 2.0 * M_PI * 11.5), 1e-12);

  p.key = "k";
  const nlohmann::json j = p;
  EXPECT_EQ(j.at("effective_mass_ratio").get<double>(), 0.0205 / 0.027);
  const PointOutcome back = j.get<PointOutcome>();
  ASSERT_TRUE(back.damper.has_value());
  EXPECT_EQ(back.damper->effectiveMass.low, p.damper->effectiveMass.low);
  EXPECT_EQ(back.damper->effectiveDamping.high, p.damper->effectiveDamping.high);
  EXPECT_EQ(back.damper->effectiveDamping.dof, p.damper->effectiveDamping.dof);
  EXPECT_EQ(back.damper->acceleration, 0.53);
}

}  // namespace
}  // namespace granudamp

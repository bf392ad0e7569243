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

}  // namespace
}  // namespace granudamp

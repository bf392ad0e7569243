// Verification against closed-form results for a single collision: Hertz's elastic impact
// (duration, peak overlap) and the restitution implied by Tsuji's alpha.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_law.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;
using testing::isolatedScene;
using testing::worldWith;

struct ImpactMeasurement {
  double duration = 0.0;     // s, zero crossings of the overlap, linearly interpolated
  double peakOverlap = 0.0;  // m
  double reboundSpeed = 0.0; // m/s, normal separation speed after the contact
};

// Head-on collision along x: two spheres approaching at `speed`, or one sphere hitting the
// left wall (x = 0) at `speed`.
ImpactMeasurement collide(bool withWall, double speed, double alpha, double dt) {
  Scene scene = isolatedScene(withWall ? 1 : 2, alpha);
  scene.time.step = dt;
  const double r = 0.003;
  const double gap = 0.2 * speed * dt;  // a fraction of a step from touching
  std::vector<Vec3> positions, velocities;
  if (withWall) {
    positions = {Vec3(r + gap, 0.05, 0.05)};
    velocities = {Vec3(-speed, 0.0, 0.0)};
  } else {
    positions = {Vec3(0.05 - r - gap / 2, 0.05, 0.05), Vec3(0.05 + r + gap / 2, 0.05, 0.05)};
    velocities = {Vec3(speed / 2, 0.0, 0.0), Vec3(-speed / 2, 0.0, 0.0)};
  }
  World world = worldWith(scene, positions, velocities);
  const auto overlap = [&]() {
    const auto& p = world.particles().position;
    return withWall ? r - p(0, 0) : 2 * r - (p.col(1) - p.col(0)).norm();
  };
  double previous = overlap();
  double start = -1.0;
  ImpactMeasurement m;
  for (long s = 1; s < 10'000'000; ++s) {
    world.step();
    const double now = overlap();
    const double t = static_cast<double>(s) * dt;
    if (previous <= 0.0 && now > 0.0) start = t - dt * now / (now - previous);
    m.peakOverlap = std::max(m.peakOverlap, now);
    if (start >= 0.0 && previous > 0.0 && now <= 0.0) {
      const double stop = t - dt * now / (now - previous);
      m.duration = stop - start;
      break;
    }
    previous = now;
  }
  for (int s = 0; s < 10; ++s) world.step();  // let the clipped force reach zero
  const auto& v = world.particles().velocity;
  m.reboundSpeed = withWall ? v(0, 0) : v(0, 1) - v(0, 0);
  return m;
}

class HertzImpact : public ::testing::TestWithParam<std::tuple<bool, double>> {};

// alpha = 0: duration 2.9433 delta_max / v and delta_max = (5 m_eff v^2 / (4 kn))^(2/5).
// With about 400 steps per contact the Verlet error is O(1e-5); 0.5% is the bound and
// would catch a wrong effective mass (factor 2 in m_eff shifts both by 30%).
TEST_P(HertzImpact, DurationAndPeakOverlapMatchHertz) {
  FloatingPointTraps traps;
  const auto [withWall, speed] = GetParam();
  const Scene scene = isolatedScene(2);
  const PairCoefficients c = withWall ? World(scene, placeParticles(scene)).wallCoefficients(0)
                                      : World(scene, placeParticles(scene)).pairCoefficients(0, 0);
  const double expectedDuration = hertzContactTime(c.kn, c.effMass, speed);
  const ImpactMeasurement m = collide(withWall, speed, 0.0, expectedDuration / 400.0);
  EXPECT_NEAR(m.duration / expectedDuration, 1.0, 5e-3);
  EXPECT_NEAR(m.peakOverlap / hertzPeakOverlap(c.kn, c.effMass, speed), 1.0, 5e-3);
  EXPECT_NEAR(m.reboundSpeed / speed, 1.0, 1e-4);  // elastic: all energy returned
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndPartners, HertzImpact,
                         ::testing::Combine(::testing::Bool(),
                                            ::testing::Values(0.05, 0.5, 2.0)));

class Restitution : public ::testing::TestWithParam<std::tuple<bool, double, double>> {};

// The measured e equals restitutionFromAlpha(alpha), whatever the speed (Tsuji's law scales
// out the speed), for pairs (m_eff = m/2) and walls (m_eff = m) alike.
TEST_P(Restitution, MeasuredMatchesAlphaAtEverySpeed) {
  FloatingPointTraps traps;
  const auto [withWall, speed, alpha] = GetParam();
  const Scene scene = isolatedScene(2, alpha);
  const PairCoefficients c = World(scene, placeParticles(scene)).pairCoefficients(0, 0);
  const double dt = hertzContactTime(c.kn, c.effMass, speed) / 400.0;
  const ImpactMeasurement m = collide(withWall, speed, alpha, dt);
  EXPECT_NEAR(m.reboundSpeed / speed / restitutionFromAlpha(alpha), 1.0, 5e-3);
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndAlphas, Restitution,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0.05, 0.5, 2.0),
                                            ::testing::Values(0.077, 0.4)));

// The clipped law's e(alpha), found by integrating the dimensionless collision, agrees with
// the closed form of the unclipped law where clipping does not matter (alpha -> 0) and is
// above it by the small amount the clipped tail adds (0.2% at alpha = 0.077).
TEST(RestitutionRelation, ClippedLawAgainstUnclippedClosedForm) {
  EXPECT_NEAR(restitutionFromAlphaUnclipped(0.077), 0.8974, 5e-5);
  EXPECT_NEAR(restitutionFromAlpha(1e-4), restitutionFromAlphaUnclipped(1e-4), 1e-6);
  const double ratio = restitutionFromAlpha(0.077) / restitutionFromAlphaUnclipped(0.077);
  EXPECT_GT(ratio, 1.001);
  EXPECT_LT(ratio, 1.004);
}

TEST(RestitutionRelation, RoundTrip) {
  for (const double e : {0.1, 0.5, 0.8974, 0.9, 0.99, 1.0}) {
    EXPECT_NEAR(restitutionFromAlpha(alphaFromRestitution(e)), e, 1e-9) << "e = " << e;
  }
  EXPECT_NEAR(alphaFromRestitution(restitutionFromAlpha(0.077)), 0.077, 1e-9);
}

}  // namespace
}  // namespace granudamp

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

// Unequal spheres (3 and 5 mm, contact stiffness from the materials): Hertz's duration and
// peak overlap with R* = r1 r2 / (r1 + r2), m* = m1 m2 / (m1 + m2) and kn = 4/3 sqrt(R*) E*
// computed here from the radii and the material, not from the engine's coefficients; with
// Tsuji's damping (eq. 8 with m*), the restitution e(alpha); momentum conserved throughout.
// Equal spheres cannot tell R* or m* from a wrong formula that agrees when r1 = r2.
TEST(UnequalPairImpact, HertzWithTheEffectiveRadiusAndMassAndTsujiRestitution) {
  FloatingPointTraps traps;
  const Material acrylic = testing::acrylic();
  const double r1 = 0.003, r2 = 0.005, speed = 0.5;
  const double m1 = acrylic.density * 4.0 / 3.0 * M_PI * r1 * r1 * r1;
  const double m2 = acrylic.density * 4.0 / 3.0 * M_PI * r2 * r2 * r2;
  const double rStar = r1 * r2 / (r1 + r2), mStar = m1 * m2 / (m1 + m2);
  const double eStar =
      acrylic.youngsModulus / (2.0 * (1.0 - acrylic.poissonRatio * acrylic.poissonRatio));
  const double kn = 4.0 / 3.0 * std::sqrt(rStar) * eStar;
  const double duration = hertzContactTime(kn, mStar, speed);
  for (const double alpha : {0.0, 0.3}) {
    SCOPED_TRACE("alpha " + std::to_string(alpha));
    Scene scene = isolatedScene(0, alpha);
    scene.contact.stiffnessParticle.reset();
    scene.species = {Species{r1, acrylic, 1}, Species{r2, acrylic, 1}};
    const double dt = duration / 400.0;
    scene.time.step = dt;
    ParticleStore placed = placeParticles(scene);
    ASSERT_EQ(placed.radius[0], r1);
    const double gap = 0.2 * speed * dt;
    // Velocities with zero total momentum: the pair's centre of mass at rest.
    const std::vector<Vec3> positions = {Vec3(0.05 - r1 - gap / 2, 0.05, 0.05),
                                         Vec3(0.05 + r2 + gap / 2, 0.05, 0.05)};
    const std::vector<Vec3> velocities = {Vec3(speed * m2 / (m1 + m2), 0.0, 0.0),
                                          Vec3(-speed * m1 / (m1 + m2), 0.0, 0.0)};
    World world = worldWith(scene, positions, velocities);
    const auto overlap = [&world, r1, r2] {
      const auto& p = world.particles().position;
      return r1 + r2 - (p.col(1) - p.col(0)).norm();
    };
    double previous = overlap(), start = -1.0, stop = -1.0, peak = 0.0;
    for (long k = 1; k < 100'000 && stop < 0.0; ++k) {
      world.step();
      const double now = overlap(), t = static_cast<double>(k) * dt;
      if (previous <= 0.0 && now > 0.0) start = t - dt * now / (now - previous);
      if (start >= 0.0 && previous > 0.0 && now <= 0.0) stop = t - dt * now / (now - previous);
      peak = std::max(peak, now);
      previous = now;
    }
    ASSERT_GT(stop, 0.0) << "the contact did not end";
    for (int k = 0; k < 10; ++k) world.step();
    const auto& v = world.particles().velocity;
    EXPECT_NEAR((m1 * v(0, 0) + m2 * v(0, 1)) / (m1 * speed), 0.0, 1e-12);
    const double rebound = v(0, 1) - v(0, 0);
    if (alpha == 0.0) {
      EXPECT_NEAR((stop - start) / duration, 1.0, 5e-3);
      EXPECT_NEAR(peak / hertzPeakOverlap(kn, mStar, speed), 1.0, 5e-3);
      EXPECT_NEAR(rebound / speed, 1.0, 1e-4);
    } else {
      EXPECT_NEAR(rebound / speed / restitutionFromAlpha(alpha), 1.0, 5e-3);
    }
  }
}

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

// Friction: rolling without slip, sliding at the Coulomb limit, rest without creep, the
// regularized sliding law's creep, and an oblique impact against rigid-body theory.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_law.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;
using testing::isolatedScene;
using testing::worldWith;

constexpr double kRadius = 0.003;
constexpr double kG = 9.81;

// A long still floor. A floor accelerating at +a_f is, in its own frame, a still floor under
// gravity (-a_f, -g, 0); accelerations below are relative to the floor.
Scene floorScene(double floorAcceleration, double mu, TangentialModel model) {
  Scene s = testing::isolatedScene(1, 0.077, mu);
  s.cavity.length = 1.2;
  s.gravity = Vec3(-floorAcceleration, -kG, 0.0);
  s.contact.tangential = model;
  s.time.step = 2.0e-6;
  return s;
}

// Starts the sphere resting on the floor at its static Hertz overlap, so no bounce.
World restingSphere(const Scene& scene, double x) {
  const World probe(scene, placeParticles(scene));
  const double mass = probe.particles().mass[0];
  const double staticOverlap = std::pow(mass * kG / probe.wallCoefficients(0).kn, 2.0 / 3.0);
  return testing::worldWith(scene, {Vec3(x, kRadius - staticOverlap, 0.05)}, {Vec3::Zero()});
}

struct Motion {
  double acceleration;         // m/s^2, x, relative to the floor, from velocities at t1, t2
  double angularAcceleration;  // rad/s^2, z
  double slipVelocity;         // m/s, contact point relative to the floor at t2
};

Motion measure(World& world, double t1, double t2) {
  const double dt = world.timeStep();
  const auto& p = world.particles();
  while (world.driveTime() < t1 - 0.5 * dt) world.step();
  const double v1 = p.velocity(0, 0), w1 = p.angularVelocity(2, 0);
  while (world.driveTime() < t2 - 0.5 * dt) world.step();
  const double v2 = p.velocity(0, 0), w2 = p.angularVelocity(2, 0);
  // Contact point of the sphere at -r y: v + w x (-r y) = (v_x + r w_z) in x.
  return Motion{(v2 - v1) / (t2 - t1), (w2 - w1) / (t2 - t1), v2 + kRadius * w2};
}

// Below a_f = 7/2 mu g a solid sphere rolls: relative acceleration -5/7 a_f (so 2/7 a_f in
// the ground frame), angular acceleration 5/7 a_f / r, no slip at the contact.
// A free sphere spinning at a constant omega turns by |omega| t about omega's axis: its
// orientation (output only, integrated every 8 steps) is that rotation to rounding, for an
// axis along z and a tilted one.
TEST(Orientation, TurnsByOmegaTimesTAboutTheSpinAxis) {
  FloatingPointTraps traps;
  for (const Vec3& omega : {Vec3(0.0, 0.0, 50.0), Vec3(12.0, -30.0, 20.0)}) {
    Scene scene = isolatedScene(1);
    scene.contact.friction = 0.5;  // a rotating model
    scene.time.step = 1e-5;
    World world = worldWith(scene, {Vec3(0.05, 0.05, 0.05)}, {Vec3::Zero()});
    world.mutableParticles().angularVelocity.col(0) = omega;
    world.trackOrientation(true);
    const long steps = 8000;  // 0.08 s
    for (long k = 0; k < steps; ++k) world.step();
    const double t = static_cast<double>(steps) * scene.time.step;
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(omega.norm() * t, omega.normalized()));
    const auto q = world.particles().orientation.col(0);
    const Eigen::Quaterniond actual(q[0], q[1], q[2], q[3]);
    EXPECT_NEAR(std::abs(actual.dot(expected)), 1.0, 1e-12)
        << "turned by " << 2.0 * std::acos(std::min(1.0, std::abs(actual.w()))) << " rad, "
        << "expected " << omega.norm() * t;
  }
}

TEST(Friction, RollsWithoutSlipBelowTheCoulombLimit) {
  FloatingPointTraps traps;
  const double mu = 0.52, floorAcceleration = 5.0;
  ASSERT_LT(floorAcceleration, 3.5 * mu * kG);
  World world = restingSphere(floorScene(floorAcceleration, mu, TangentialModel::Mindlin), 1.1);
  const Motion m = measure(world, 0.05, 0.2);
  EXPECT_NEAR(m.acceleration / (-5.0 / 7.0 * floorAcceleration), 1.0, 2e-3);
  EXPECT_NEAR(m.angularAcceleration / (5.0 / 7.0 * floorAcceleration / kRadius), 1.0, 2e-3);
  EXPECT_LT(std::abs(m.slipVelocity), 1e-6);
  EXPECT_NEAR((m.acceleration + floorAcceleration) / floorAcceleration, 2.0 / 7.0, 1e-3);
}

// Above the limit it slides: the friction force is mu m g, so the ground-frame acceleration
// is mu g and the spin-up 5/2 mu g / r; the dissipation is mu m g times the slip distance.
TEST(Friction, SlidesUnderTheCoulombForceAboveTheLimit) {
  FloatingPointTraps traps;
  const double mu = 0.3, floorAcceleration = 20.0;
  ASSERT_GT(floorAcceleration, 3.5 * mu * kG);
  World world = restingSphere(floorScene(floorAcceleration, mu, TangentialModel::Mindlin), 1.1);
  const double mass = world.particles().mass[0];
  const double x0 = world.particles().position(0, 0);
  const Motion m = measure(world, 0.05, 0.15);
  EXPECT_NEAR((m.acceleration + floorAcceleration) / (mu * kG), 1.0, 2e-3);
  EXPECT_NEAR(m.angularAcceleration / (2.5 * mu * kG / kRadius), 1.0, 2e-3);
  // Slip distance from the motion: the contact point moves by the integral of the slip
  // velocity, (-a_f + mu g + 5/2 mu g) t^2 / 2 for constant slip acceleration.
  const double t = world.driveTime();
  const double slipDistance = std::abs(-floorAcceleration + 3.5 * mu * kG) * t * t / 2.0;
  EXPECT_NEAR(world.ledger().friction / (mu * mass * kG * slipDistance), 1.0, 5e-3);
  EXPECT_LT(world.particles().position(0, 0), x0);
}

// With rotation switched off (contact.rotation = false) the sphere cannot roll: below
// a_f = mu g the contact sticks and it moves with the floor; above, it slides with ground-frame
// acceleration mu g. Spins stay exactly zero either way.
TEST(Friction, WithoutRotationStickBelowMuGAndSlideAbove) {
  FloatingPointTraps traps;
  const double mu = 0.52;
  for (const double floorAcceleration : {0.8 * mu * kG, 1.5 * mu * kG}) {
    Scene scene = floorScene(floorAcceleration, mu, TangentialModel::Mindlin);
    scene.contact.rotation = false;
    World world = restingSphere(scene, 1.1);
    const Motion m = measure(world, 0.05, 0.15);
    const double expected = floorAcceleration < mu * kG ? 0.0 : mu * kG - floorAcceleration;
    EXPECT_NEAR(m.acceleration, expected, 2e-3 * floorAcceleration) << floorAcceleration;
    EXPECT_EQ(world.particles().angularVelocity.col(0).norm(), 0.0);
    EXPECT_FALSE(world.activeTerms().rotation);
    EXPECT_TRUE(world.activeTerms().friction);
    EXPECT_EQ(world.activeTerms().wallsTouched, 1u << 2);  // the floor only
  }
}

// The same through a moving wall (the friction tests above tilt gravity instead): a sphere
// without rotation on the floor of a cavity shaken as X = a sin(wt), starting with the
// floor's velocity. Rigid Coulomb contact, integrated here on its own: the sphere moves with
// the floor while |a w^2 sin(wt)| <= mu g, and otherwise slides at mu g against its velocity
// relative to the floor, until that velocity is zero again. Below mu g it never slips; at
// twice mu g it slips and sticks twice a period. The engine's sphere follows within a small
// fraction of the floor's speed a w (its Mindlin spring and Hertz floor are not rigid).
TEST(Friction, OnAShakenFloorSticksBelowMuGAndSlipsWithTheRightVelocityAbove) {
  FloatingPointTraps traps;
  const double mu = 0.52, frequency = 10.0, w = 2.0 * M_PI * frequency;
  for (const double peakAcceleration : {0.6 * mu * kG, 2.0 * mu * kG}) {
    SCOPED_TRACE("floor acceleration " + std::to_string(peakAcceleration));
    Scene scene = floorScene(0.0, mu, TangentialModel::Mindlin);
    scene.contact.rotation = false;
    scene.excitation.mode = ExcitationMode::Prescribed;
    scene.excitation.frequency = frequency;
    scene.excitation.amplitude = peakAcceleration / (w * w);
    const double a = scene.excitation.amplitude, dt = scene.time.step;
    World world = restingSphere(scene, 0.6);
    world.setDrive(CavityDrive::Prescribed);
    world.shiftParticleVelocities(a * w);
    // The rigid reference: the sphere's velocity relative to the floor, u.
    double u = 0.0, worst = 0.0;
    bool slipped = false;
    const long steps = std::lround(2.0 / frequency / dt);  // two periods
    for (long k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) * dt;
      world.step();
      const double floorAcceleration = -a * w * w * std::sin(w * (t - 0.5 * dt));
      if (u != 0.0 || std::abs(floorAcceleration) > mu * kG) {  // slides
        slipped = true;
        const double before = u;
        const double sign =
            u != 0.0 ? (u > 0.0 ? 1.0 : -1.0) : (floorAcceleration > 0.0 ? -1.0 : 1.0);
        u += (-mu * kG * sign - floorAcceleration) * dt;
        if (before != 0.0 && (u > 0.0) != (before > 0.0)) u = 0.0;  // slides to a stop
      }
      const double floorVelocity = a * w * std::cos(w * t);
      worst = std::max(worst, std::abs(world.particles().velocity(0, 0) - (floorVelocity + u)));
    }
    EXPECT_EQ(slipped, peakAcceleration > mu * kG);
    // Measured: 0.014% of a w sticking, 0.75% slipping (the spring's lag at each change);
    // the wall's velocity taken with the wrong sign is off by 160-200%.
    EXPECT_LT(worst, (slipped ? 0.02 : 0.001) * a * w);
  }
}

// On a still, level floor a resting sphere stays put: the walls and the integrator create no
// spurious tangential force (no creep, no chatter).
TEST(Friction, RestingSphereNeitherCreepsNorChatters) {
  FloatingPointTraps traps;
  World world = restingSphere(floorScene(0.0, 0.52, TangentialModel::Mindlin), 0.6);
  const Vec3 start = world.particles().position.col(0);
  for (int s = 0; s < 500'000; ++s) world.step();  // 1 s
  const Vec3 drift = world.particles().position.col(0) - start;
  EXPECT_LT(drift.norm(), 1e-12);
  EXPECT_LT(world.particles().velocity.col(0).norm(), 1e-9);
  EXPECT_LT(world.particles().angularVelocity.col(0).norm(), 1e-6);
}

// A sphere launched sliding (v0, no spin) on a still floor: friction turns slip into rolling,
// which ends at v = 5/7 v0 (rigid-body theory), after which the contact sticks: no creep
// (zero slip) and no chatter (the speed stays constant; no rolling resistance is modelled).
TEST(Friction, SlidingSphereEndsRollingAtFiveSevenths) {
  FloatingPointTraps traps;
  const double v0 = 0.05;
  World world = restingSphere(floorScene(0.0, 0.52, TangentialModel::Mindlin), 0.6);
  world.mutableParticles().velocity(0, 0) = v0;
  world.refreshForces();
  const Motion late = measure(world, 0.1, 0.2);
  const auto& p = world.particles();
  EXPECT_NEAR(p.velocity(0, 0) / (5.0 / 7.0 * v0), 1.0, 1e-3);
  EXPECT_LT(std::abs(late.slipVelocity), 1e-7);
  EXPECT_LT(std::abs(late.acceleration), 1e-6);
  EXPECT_NEAR(-p.angularVelocity(2, 0) * kRadius / p.velocity(0, 0), 1.0, 1e-5);
}

// The regularized sliding law (eq. (9) made linear below v_reg) cannot stick: to carry the
// rolling friction force 2/7 m a_f it must slip at v_reg (2/7) a_f / (mu g). The Mindlin
// spring carries it at zero slip. This is the measured cost of the regularization.
TEST(Friction, RegularizedSlidingLawCreepsAtThePredictedSpeed) {
  FloatingPointTraps traps;
  const double mu = 0.52, floorAcceleration = 5.0;
  Scene scene = floorScene(floorAcceleration, mu, TangentialModel::Sliding);
  World world = restingSphere(scene, 1.1);
  const Motion m = measure(world, 0.05, 0.2);
  const double predicted = -scene.contact.slipVelocity * (2.0 / 7.0) * floorAcceleration / (mu * kG);
  EXPECT_NEAR(m.slipVelocity / predicted, 1.0, 1e-2);
  EXPECT_NEAR(m.acceleration / (-5.0 / 7.0 * floorAcceleration), 1.0, 2e-3);
}

// Oblique impact on a wall (Chung and Ooi 2011, test 4) in the gross-sliding regime,
// tan(theta) > 7/2 mu (1 + e): rigid-body theory gives v_t' = v_t - mu (1 + e) v_n and
// spin w' = 5/2 mu (1 + e) v_n / r.
TEST(Friction, ObliqueImpactMatchesRigidBodyReboundWhenSliding) {
  FloatingPointTraps traps;
  const double mu = 0.3, speed = 1.0;
  for (const double degrees : {70.0, 80.0}) {
    const double theta = degrees * M_PI / 180.0;
    Scene scene = testing::isolatedScene(1, 0.0, mu);
    scene.time.step = 2.0e-7;
    const double vn = speed * std::cos(theta), vt = speed * std::sin(theta);
    ASSERT_GT(vt / vn, 3.5 * mu * 2.0);
    World world = testing::worldWith(scene, {Vec3(0.05, kRadius + 1e-7, 0.05)},
                                     {Vec3(vt, -vn, 0.0)});
    for (int s = 0; s < 20'000; ++s) world.step();  // 4 ms: several contact times
    const auto& p = world.particles();
    const double e = 1.0;  // alpha = 0
    EXPECT_NEAR(p.velocity(1, 0) / vn, e, 1e-3) << degrees;
    EXPECT_NEAR(p.velocity(0, 0) / (vt - mu * (1 + e) * vn), 1.0, 1e-2) << degrees;
    EXPECT_NEAR(-p.angularVelocity(2, 0) / (2.5 * mu * (1 + e) * vn / kRadius), 1.0, 1e-2)
        << degrees;
  }
}

// An oblique impact of unequal spheres (3 and 5 mm, elastic), gliding past each other along y
// while they close along x, sliding throughout (mu = 0.1) and sticking (mu = 10). Whatever
// the regime, one tangential impulse J_t acts on both with the paper's arms (eq. 11: r n x f):
// momentum is conserved, the spins are r_i J_t / I_i, so w1 / w2 = m2 r2 / (m1 r1) exactly,
// and w1 is r1 / I1 times sphere 1's impulse across the line of centres. Sliding throughout
// ((7/2) mu (1 + e) v_n < v_t, with m* as for a wall), J_t = mu J_n and J_n = m* (1 + e) v_n:
// sphere 1's tangential velocity changes by mu (1 + e) v_n m* / m1. Sticking, J_t stays below.
TEST(Friction, ObliqueUnequalPairSharesOneImpulseWithThePapersArms) {
  FloatingPointTraps traps;
  const double r1 = 0.003, r2 = 0.005, vn = 0.3;
  for (const auto& [mu, vt] : {std::pair{0.1, 1.0}, std::pair{10.0, 0.2}}) {
    SCOPED_TRACE("mu " + std::to_string(mu));
    Scene scene = isolatedScene(0, 0.0, mu);
    scene.contact.stiffnessParticle.reset();
    scene.species = {Species{r1, testing::acrylic(), 1}, Species{r2, testing::acrylic(), 1}};
    scene.time.step = 1e-7;
    const ParticleStore placed = placeParticles(scene);
    const double m1 = placed.mass[0], m2 = placed.mass[1], mStar = m1 * m2 / (m1 + m2);
    // Zero total momentum; 1 moves along +x and +y relative to 2.
    const Vec3 relative(vn, vt, 0.0);
    World world = worldWith(scene, {Vec3(0.05 - r1 - 1e-8, 0.05, 0.05), Vec3(0.05 + r2, 0.05, 0.05)},
                            {relative * (m2 / (m1 + m2)), -relative * (m1 / (m1 + m2))});
    // The impulse on sphere 1 along the line of centres and across it, step by step (the
    // line turns by about 1% while they touch), and the spin that impulse gives with arm r1.
    double normalImpulse = 0.0, tangentialImpulse = 0.0, spinFromImpulse = 0.0;
    const auto lineOfCentres = [&world] {
      const auto& x = world.particles().position;
      return Vec3((x.col(1) - x.col(0)).normalized());
    };
    for (int s = 0; s < 10'000; ++s) {  // 1 ms: the contact lasts ~0.1 ms
      const Vec3 before = world.particles().velocity.col(0), nBefore = lineOfCentres();
      world.step();
      const Vec3 n = (nBefore + lineOfCentres()).normalized();
      const Vec3 impulse = m1 * (world.particles().velocity.col(0) - before);
      normalImpulse -= impulse.dot(n);
      tangentialImpulse -= impulse.dot(Vec3::UnitZ().cross(n));
      spinFromImpulse += r1 / (0.4 * m1 * r1 * r1) * n.cross(impulse).z();
    }
    const auto& p = world.particles();
    const Vec3 momentum = m1 * p.velocity.col(0) + m2 * p.velocity.col(1);
    EXPECT_LT(momentum.norm(), 1e-12 * m1 * vt);
    const double w1 = p.angularVelocity(2, 0), w2 = p.angularVelocity(2, 1);
    ASSERT_GT(std::abs(w1), 1.0);  // the impulse turned them
    EXPECT_NEAR(w1 / w2, m2 * r2 / (m1 * r1), 1e-9 * m2 * r2 / (m1 * r1));
    EXPECT_NEAR(w1 / spinFromImpulse, 1.0, 1e-3);
    // e = 1 (alpha = 0); the instantaneous impact's J_n, less the 1.3% the turning line of
    // centres takes at v_t / v_n = 3.3
    EXPECT_NEAR(normalImpulse / (2.0 * mStar * vn), 1.0, 0.02);
    if (mu < 1.0) {
      ASSERT_LT(3.5 * mu * 2.0 * vn, vt);
      EXPECT_NEAR(tangentialImpulse / (mu * normalImpulse), 1.0, 0.01);
    } else {
      EXPECT_GT(tangentialImpulse, 0.0);
      EXPECT_LT(tangentialImpulse, 0.5 * mu * normalImpulse);
    }
  }
}

}  // namespace
}  // namespace granudamp

// The contact law alone: coefficients from eqs. (6)-(8), the force's sign and value,
// Newton's third law in the pair loop, the Coulomb cap.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_kernel.hpp"
#include "contact_law.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

const Material kSteel{7850.0, 206e9, 0.30};
const Material kLead{11340.0, 16e9, 0.44};

TEST(ContactCoefficients, HertzStiffnessFollowsEquationsSixAndSeven) {
  ContactSettings settings;
  const double r = 0.003, m = 1e-3;
  const PairCoefficients pair = makePairCoefficients(r, m, kSteel, r, m, kLead, settings, {});
  // Eq. (6): 4/3 sqrt(r r / (r + r)) E_i E_j / ((1 - nu_i^2) E_j + (1 - nu_j^2) E_i).
  const double eq6 = 4.0 / 3.0 * std::sqrt(r * r / (2 * r)) * kSteel.youngsModulus *
                     kLead.youngsModulus /
                     ((1 - 0.09) * kLead.youngsModulus + (1 - 0.44 * 0.44) * kSteel.youngsModulus);
  EXPECT_NEAR(pair.kn / eq6, 1.0, 1e-12);
  const PairCoefficients wall =
      makePairCoefficients(r, m, kSteel, kInfinite, kInfinite, kLead, settings, {});
  const double eq7 = 4.0 * std::sqrt(r) / 3.0 * kSteel.youngsModulus * kLead.youngsModulus /
                     ((1 - 0.09) * kLead.youngsModulus + (1 - 0.44 * 0.44) * kSteel.youngsModulus);
  EXPECT_NEAR(wall.kn / eq7, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(wall.effMass, m);
  EXPECT_DOUBLE_EQ(pair.effMass, m / 2);
  // Eq. (8) with m_eff; Mindlin's kt for identical materials: 8 G* sqrt(R*), G* = G / (2 (2 - nu)).
  EXPECT_DOUBLE_EQ(pair.dampN, settings.alpha * std::sqrt(m / 2 * pair.kn));
  const PairCoefficients same = makePairCoefficients(r, m, kSteel, r, m, kSteel, settings, {});
  const double shear = kSteel.youngsModulus / (2 * 1.3);
  EXPECT_NEAR(same.kt / (8.0 * shear / (2 * 1.7) * std::sqrt(r / 2)), 1.0, 1e-12);
  // A given kn keeps the same tangential-to-normal ratio.
  const PairCoefficients given = makePairCoefficients(r, m, kSteel, r, m, kSteel, settings, 1e7);
  EXPECT_NEAR(given.kt / given.kn, same.kt / same.kn, 1e-12);
}

// contact.stiffness_scale multiplies kn, given or from the materials; the tangential
// stiffness keeps its ratio and both dashpots follow sqrt(kn) (eq. 8), so the restitution,
// a function of alpha alone, is kept.
TEST(ContactCoefficients, StiffnessScaleSoftensEveryTermAndKeepsTheRestitution) {
  ContactSettings settings;
  ContactSettings softer = settings;
  softer.stiffnessScale = 1.0 / 3.0;
  const double r = 0.003, m = 1e-3;
  for (const std::optional<double> given : {std::optional<double>{}, std::optional<double>{1e7}}) {
    const PairCoefficients c = makePairCoefficients(r, m, kSteel, r, m, kSteel, settings, given);
    const PairCoefficients s = makePairCoefficients(r, m, kSteel, r, m, kSteel, softer, given);
    EXPECT_NEAR(s.kn / c.kn, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(s.kt / c.kt, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(s.dampN / c.dampN, std::sqrt(1.0 / 3.0), 1e-15);
    EXPECT_NEAR(s.dampT / c.dampT, std::sqrt(1.0 / 3.0), 1e-15);
    // The contact lasts 3^(2/5) as long; the same alpha is the same restitution.
    EXPECT_NEAR(hertzContactTime(s.kn, s.effMass, 1.0) / hertzContactTime(c.kn, c.effMass, 1.0),
                std::pow(3.0, 0.4), 1e-12);
  }
}

struct Probe {
  PairCoefficients c;
  ContactHistory h;
  EnergyLedger ledger;
};

Probe probe(double mu) {
  ContactSettings s;
  s.friction = mu;
  return Probe{makePairCoefficients(0.003, 1e-4, kSteel, 0.003, 1e-4, kSteel, s, 1e7), {}, {}};
}

using Damped = ContactModel<true, TangentialModel::Mindlin>;

TEST(ContactKernel, NormalForceIsRepulsiveHertzPlusTsujiDamping) {
  Probe p = probe(0.5);
  const Vec3 n(1, 0, 0);  // from i to j
  const double delta = 1e-5, approach = 0.2;
  const ContactForce f = evaluateContact<Damped>(p.c, 1e-3, n, delta, Vec3(approach, 0, 0),
                                                 1e-6, p.h, p.ledger);
  const double expected = p.c.kn * std::pow(delta, 1.5) + p.c.dampN * std::pow(delta, 0.25) * approach;
  EXPECT_NEAR(f.force.x(), -expected, 1e-9 * expected);  // pushes i away from j
  EXPECT_DOUBLE_EQ(f.force.y(), 0.0);
  // Separating fast: damping would pull; the total is clipped at zero (no adhesion).
  Probe q = probe(0.5);
  const ContactForce pull = evaluateContact<Damped>(q.c, 1e-3, n, 1e-9, Vec3(-50.0, 0, 0), 1e-6,
                                                    q.h, q.ledger);
  EXPECT_DOUBLE_EQ(pull.force.norm(), 0.0);
}

TEST(ContactKernel, TangentialForceOpposesSlipAndIsCappedAtCoulomb) {
  const double mu = 0.3;
  Probe p = probe(mu);
  const Vec3 n(0, -1, 0);  // i above j, normal pointing down to j
  const double delta = 2e-5;
  const Vec3 slide(0.5, 0, 0);  // i's contact point moves +x relative to j
  ContactForce f{};
  for (int s = 0; s < 2000; ++s) {
    f = evaluateContact<Damped>(p.c, 1e-3, n, delta, slide, 1e-6, p.h, p.ledger);
  }
  const double normal = -f.force.dot(n);
  EXPECT_GT(normal, 0.0);
  EXPECT_LT(f.tangential.x(), 0.0);
  EXPECT_NEAR(f.tangential.norm(), mu * normal, 1e-9 * normal);  // sliding: on the cone
  EXPECT_NEAR(f.tangential.dot(n), 0.0, 1e-15);
  EXPECT_GT(p.ledger.friction, 0.0);
  // Small tangential displacement: sticks, force = -k_t xi below the cap.
  Probe q = probe(mu);
  const ContactForce stick =
      evaluateContact<ContactModel<false, TangentialModel::Mindlin>>(q.c, 1e-3, n, delta,
                                                                      Vec3(1e-3, 0, 0), 1e-6, q.h, q.ledger);
  EXPECT_NEAR(stick.tangential.x(), -q.c.kt * std::sqrt(delta) * 1e-9, 1e-20);
  EXPECT_LT(stick.tangential.norm(), mu * (-stick.force.dot(n)));
}

// In slip the spring is reset to hold the Coulomb force (`coulomb`), or the Coulomb force
// less the dashpot's (`coulomb_less_dashpot`, LAMMPS): then spring and dashpot together give
// exactly the capped force at that step.
TEST(ContactKernel, SlipResetsTheSpringByTheChosenRule) {
  const double mu = 0.3, delta = 2e-5, dt = 1e-6;
  const Vec3 n(0, -1, 0), slide(0.5, 0, 0);
  for (const bool lessDashpot : {false, true}) {
    ContactSettings s;
    s.friction = mu;
    s.slipSpringLessDashpot = lessDashpot;
    Probe p{makePairCoefficients(0.003, 1e-4, kSteel, 0.003, 1e-4, kSteel, s, 1e7), {}, {}};
    ContactForce f{};
    for (int step = 0; step < 2000; ++step) {  // loads the spring until it slips
      f = evaluateContact<Damped>(p.c, 1e-3, n, delta, slide, dt, p.h, p.ledger);
    }
    const double normal = -f.force.dot(n);
    ASSERT_NEAR(f.tangential.norm(), mu * normal, 1e-9 * normal);  // it slips
    const double kt = p.c.kt * std::sqrt(delta);
    const Vec3 dashpot = -p.c.dampT * std::pow(delta, 0.25) * slide;
    const Vec3 springForce = -kt * p.h.spring;
    const Vec3 expected = lessDashpot ? Vec3(f.tangential - dashpot) : f.tangential;
    EXPECT_NEAR((springForce - expected).norm(), 0.0, 1e-12 * normal) << lessDashpot;
    EXPECT_GT(dashpot.norm(), 0.01 * normal);  // the two rules differ by a visible amount
  }
}

// A stuck spring whose contact normal turns is carried into the new tangent plane with its
// length kept (LAMMPS), so a rolling pair neither gains nor loses tangential load.
TEST(ContactKernel, SpringFollowsARotatingNormalKeepingItsLength) {
  Probe p = probe(10.0);  // a large mu: stays stuck
  const double delta = 2e-5;
  const Vec3 n0(0, -1, 0);
  evaluateContact<Damped>(p.c, 1e-3, n0, delta, Vec3(0.01, 0, 0), 1e-6, p.h, p.ledger);
  const double length = p.h.spring.norm();
  ASSERT_GT(length, 0.0);
  const double angle = 0.3;
  const Vec3 n1(std::sin(angle), -std::cos(angle), 0);
  evaluateContact<Damped>(p.c, 1e-3, n1, delta, Vec3::Zero(), 1e-6, p.h, p.ledger);
  EXPECT_NEAR(p.h.spring.norm(), length, 1e-12 * length);
  EXPECT_NEAR(p.h.spring.dot(n1), 0.0, 1e-12 * length);
}

// In the world, a pair's forces are equal and opposite and the torques follow eq. (11).
TEST(ContactKernel, PairLoopObeysNewtonsThirdLaw) {
  Scene scene = testing::isolatedScene(2, 0.077, 0.5);
  World world = testing::worldWith(
      scene, {Vec3(0.05, 0.05, 0.05), Vec3(0.05 + 0.006 - 1e-5, 0.0502, 0.05)},
      {Vec3(0.1, 0.05, -0.02), Vec3(-0.1, 0.0, 0.03)});
  world.mutableParticles().angularVelocity.col(0) = Vec3(3, -2, 5);
  world.refreshForces();
  for (int s = 0; s < 20; ++s) world.step();
  const auto& p = world.particles();
  ASSERT_GT(p.force.col(0).norm(), 0.0);
  EXPECT_LT((p.force.col(0) + p.force.col(1)).norm(), 1e-12 * p.force.col(0).norm());
  // Both torques point the same way, scaled by each radius (equal radii here).
  EXPECT_LT((p.torque.col(0) - p.torque.col(1)).norm(), 1e-12 * p.torque.col(0).norm() + 1e-30);
  EXPECT_GT(p.torque.col(0).norm(), 0.0);
}

}  // namespace
}  // namespace granudamp

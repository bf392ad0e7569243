// Energy: conservation in the conservative limit, the full balance with every dissipative
// term on, and the ledger's terms one by one against closed forms. The ledger books each
// force's work with the trapezoid rule on the forces the integrator applied, so only the
// integrator's error in the Hertz springs remains; the balance alone closes on the engine's
// own forces (twice the damping would still balance), hence the terms' own checks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>

#include "contact_law.hpp"
#include "reference_impact_damper.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

// alpha = 0, mu = 0, c = 0: 120 particles colliding in the Table-1 cavity (with gravity and
// the primary free to move) keep their total energy over 1e5 steps of 1 us (about 100 steps
// per collision; the drift of the symplectic Verlet scheme stays bounded and falls as dt^2).
// The drift is measured against the kinetic energy put in: gravity's zero is arbitrary.
TEST(EnergyConservation, ElasticFrictionlessBoxKeepsTotalEnergy) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(120);
  scene.contact.alpha = 0.0;
  scene.contact.friction = 0.0;
  scene.primary.damping = 0.0;
  scene.excitation.amplitude = 0.0;
  scene.time.step = 1.0e-6;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  testing::stir(world, 0.3);
  const EnergyState initial = world.energyState();
  const double scale = initial.translational;
  double worst = 0.0;
  for (int s = 1; s <= 100'000; ++s) {
    world.step();
    if (s % 1000 == 0) {
      worst = std::max(worst, std::abs(world.energyState().total() - initial.total()) / scale);
    }
  }
  EXPECT_LT(worst, 1e-5);
  // The test is not vacuous: energy moved between its stores.
  const EnergyState final = world.energyState();
  EXPECT_GT(std::abs(final.gravity - initial.gravity), 1e-2 * scale);
  EXPECT_GT(final.primaryKinetic + final.primarySpring, 0.0);
}

// Everything on (Tsuji damping, Mindlin friction with rotation, primary damper, base
// excitation): work in = stored change + dissipated within 1e-4 over settling and a period
// of shaking (measured 3e-6; each channel 15% of the dissipation or more), with the contact
// law in double and in single precision (its roundings, 6e-8 a force, must not open the
// balance). Short, for the sanitizer pass: the balance is closed at every step or not at all.
void expectBalanceClosesWithAllDissipationOn(ForcePrecision precision) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(100);
  scene.time.settle = 0.05;
  scene.time.duration = 0.1;
  scene.time.window = 0.09;
  scene.contact.precision = precision;
  const RunResult r = runSimulation(scene);
  EXPECT_LT(r.balance.relativeError, 1e-4);
  // Each dissipative channel took part, so each is checked by the balance.
  EXPECT_GT(r.ledger.normalDamping, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.ledger.friction, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.ledger.primaryDamping, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.balance.workIn, 0.0);
}

TEST(EnergyBalance, ClosesWithAllDissipationOn) {
  expectBalanceClosesWithAllDissipationOn(ForcePrecision::Double);
}

TEST(EnergyBalance, ClosesWithAllDissipationOnInSinglePrecision) {
  expectBalanceClosesWithAllDissipationOn(ForcePrecision::Single);
}

// The same balance in the prescribed (shaker) mode, where the walls put the work in. What is
// left over is the integrator's error in the Hertz springs, which damping makes asymmetric
// between loading and unloading: it must fall as dt^2 (halving the step divides it by 4).
TEST(EnergyBalance, ClosesInPrescribedModeAndConvergesAtSecondOrder) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(100);
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.amplitude = 3.0e-3;
  scene.time.settle = 0.1;
  scene.time.duration = 0.3;
  scene.time.window = 0.1;
  const RunResult coarse = runSimulation(scene);
  EXPECT_LT(coarse.balance.relativeError, 1e-4);
  EXPECT_GT(coarse.balance.workIn, 0.0);
  EXPECT_GT(coarse.powerInput, 0.0);
  scene.time.step /= 2.0;
  const RunResult fine = runSimulation(scene);
  const double order = std::log2(coarse.balance.residual / fine.balance.residual);
  EXPECT_GT(order, 1.5);
  EXPECT_LT(order, 2.5);
}

// One head-on impact with Tsuji's damping: the normal damping the ledger books is the kinetic
// energy the impact took, 1/2 m* v^2 (1 - e^2) with e = e(alpha) (verify_impact checks e to
// 0.5%, so 1 - e^2 to 1.5% at e = 0.6) and, to the integrator's error, what the velocities
// lost. Unequal spheres (3 and 5 mm) so that m* is not m / 2; a wall impact has m* = m.
TEST(LedgerTerms, NormalDampingPerImpactIsTheKineticEnergyLost) {
  FloatingPointTraps traps;
  const double alpha = alphaFromRestitution(0.6), speed = 0.5, r1 = 0.003, r2 = 0.005;
  for (const bool withWall : {false, true}) {
    SCOPED_TRACE(withWall ? "sphere on a wall" : "unequal pair");
    Scene scene = testing::isolatedScene(0, alpha);
    scene.contact.stiffnessParticle.reset();
    scene.species = {Species{r1, testing::acrylic(), 1}};
    if (!withWall) scene.species.push_back(Species{r2, testing::acrylic(), 1});
    scene.time.step = 1.0e-7;
    const ParticleStore placed = placeParticles(scene);
    const double m1 = placed.mass[0], m2 = withWall ? 0.0 : placed.mass[1];
    const double mStar = withWall ? m1 : m1 * m2 / (m1 + m2);
    const double gap = 1.0e-8;
    World world =
        withWall ? testing::worldWith(scene, {Vec3(r1 + gap, 0.05, 0.05)}, {Vec3(-speed, 0, 0)})
                 : testing::worldWith(
                       scene, {Vec3(0.05 - r1 - gap, 0.05, 0.05), Vec3(0.05 + r2, 0.05, 0.05)},
                       {Vec3(speed * m2 / (m1 + m2), 0, 0), Vec3(-speed * m1 / (m1 + m2), 0, 0)});
    const double before = world.energyState().translational;
    for (int s = 0; s < 20'000; ++s) world.step();  // 2 ms: the contact (~0.2 ms) and after
    const double lost = before - world.energyState().translational;
    const double e = restitutionFromAlpha(alpha);
    const double expected = 0.5 * mStar * speed * speed * (1.0 - e * e);
    EXPECT_NEAR(world.ledger().normalDamping / expected, 1.0, 0.015);
    EXPECT_NEAR(world.ledger().normalDamping / lost, 1.0, 1e-4);
    EXPECT_EQ(world.ledger().friction, 0.0);
  }
}

// The bare oscillator started on its steady motion x = a Im(H e^(i w t)): over whole periods
// the damper dissipates, and the support puts in, pi c w a^2 |H - 1|^2 a period (the relative
// motion x - u has amplitude a |H - 1|). 1e4 steps a period leave 1e-4 of Verlet error.
class BareOscillatorLedger : public ::testing::TestWithParam<double> {};

TEST_P(BareOscillatorLedger, DamperAndSupportWorkArePiCOmegaRelativeAmplitudeSquared) {
  FloatingPointTraps traps;
  Scene scene;
  scene.species.clear();
  scene.excitation.frequency = GetParam();
  const double omega = 2.0 * M_PI * GetParam(), a = scene.excitation.amplitude;
  scene.time.step = 1.0 / (GetParam() * 10'000);
  const reference::Oscillator o{scene.primary.mass, scene.primary.stiffness,
                                scene.primary.damping};
  const std::complex<double> h = reference::baseExcitedResponse(o, omega);
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled, a * h.imag(), a * omega * h.real());
  const int periods = 5;
  for (int s = 0; s < periods * 10'000; ++s) world.step();
  const double perPeriod = M_PI * o.damping * omega * a * a * std::norm(h - 1.0);
  EXPECT_NEAR(world.ledger().primaryDamping / (periods * perPeriod), 1.0, 1e-3);
  EXPECT_NEAR(world.ledger().supportWork / (periods * perPeriod), 1.0, 1e-3);
}

// Below, at (11.77 Hz) and above the resonance: the relative amplitude |H - 1| changes 20-fold.
INSTANTIATE_TEST_SUITE_P(Frequencies, BareOscillatorLedger, ::testing::Values(8.0, 11.77, 15.0));

// Prescribed mode, one frictionless sphere without gravity in a cavity moved as a sin(w t),
// started on the symmetric motion with one impact on each wall a cycle
// (reference::rigidCavityTwoImpactSolutions, instantaneous impacts): after 30 periods it
// still strikes twice a period, and the walls' work over the next 20 is that motion's
// dissipation, 2 m V^2 (1 + e) / (1 - e) per impact, which normal damping took. The contact
// lasts ~0.2% of a period; 1.5% is the bound (measured 0.7% and 0.5%). The other branch's
// power is 2-3 times lower.
struct RigidCavityPoint {
  double frequency;  // Hz
  double clearance;  // m, the sphere centre's travel between the walls
};

class RigidCavityPower : public ::testing::TestWithParam<RigidCavityPoint> {};

TEST_P(RigidCavityPower, WallWorkIsTheTwoImpactMotionsDissipation) {
  FloatingPointTraps traps;
  const auto [frequency, clearance] = GetParam();
  const double radius = 0.003, restitution = 0.6, amplitude = 3.0e-3;
  const double omega = 2.0 * M_PI * frequency;
  Scene scene = testing::table1Scene(1);
  scene.gravity = Vec3::Zero();
  scene.contact.friction = 0.0;
  scene.contact.alpha = alphaFromRestitution(restitution);
  scene.cavity.length = clearance + 2.0 * radius;
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.amplitude = amplitude;
  scene.excitation.frequency = frequency;
  const double mass = testing::acrylic().density * 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  const auto solutions = reference::rigidCavityTwoImpactSolutions(mass, restitution, clearance,
                                                                  amplitude, omega);
  ASSERT_EQ(solutions.size(), 2u);
  // The faster motion is the stable one: started on the slower one, the sphere leaves it
  // (for the faster at 11.2 Hz, for a dribble at 8 Hz).
  const reference::RigidCavitySolution& s = solutions[0];
  // At t = 0 the sphere is in flight from the +x wall's impact at phase s.phase or from the
  // -x wall's half a period earlier (the more recent one).
  const bool fromPlusWall = s.phase > M_PI;
  const double impact = fromPlusWall ? s.phase - 2.0 * M_PI : s.phase - M_PI;  // <= 0
  const double side = fromPlusWall ? 1.0 : -1.0;
  const double x = 0.5 * scene.cavity.length + amplitude * std::sin(impact) +
                   side * (0.5 * clearance + s.particleSpeed * impact / omega);
  World world = testing::worldWith(scene, {Vec3(x, 0.019, 0.019)},
                                   {Vec3(-side * s.particleSpeed, 0.0, 0.0)});
  world.setDrive(CavityDrive::Prescribed);
  const long perPeriod = std::lround(1.0 / (frequency * scene.time.step));
  for (long k = 0; k < 30 * perPeriod; ++k) world.step();
  const EnergyLedger before = world.ledger();
  testing::WallImpacts walls(scene.cavity.length, clearance);
  int impacts = 0;
  for (long k = 0; k < 20 * perPeriod; ++k) {
    world.step();
    impacts += walls.struck(world);
  }
  const double seconds = 20.0 * static_cast<double>(perPeriod) * scene.time.step;
  const double power = (world.ledger().wallWork - before.wallWork) / seconds;
  const double damping = (world.ledger().normalDamping - before.normalDamping) / seconds;
  EXPECT_EQ(impacts, 40);
  EXPECT_NEAR(power / s.power, 1.0, 0.015);
  EXPECT_NEAR(damping / power, 1.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(TwoImpactRegime, RigidCavityPower,
                         ::testing::Values(RigidCavityPoint{11.2, 0.02},
                                           RigidCavityPoint{8.0, 0.03}));

}  // namespace
}  // namespace granudamp

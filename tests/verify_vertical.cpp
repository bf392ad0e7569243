// Verification of the vertical drive against closed forms: the bouncing ball's period-1 orbit
// on a shaken floor, and the static equilibrium the primary's x is measured from. Scenes are
// built in the user's frame (y up) and run as the engine runs them (engineScene).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact_law.hpp"
#include "drive_frame.hpp"
#include "number_format.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

constexpr double kGravity = 9.81;  // m/s^2

// The bouncing ball (Holmes 1982; Luck & Mehta 1993): a ball on a floor at X = a sin(w t),
// impacts v' - V = -e (v - V). On the period-1 orbit it leaves the floor at phase phi with
// v' = g T / 2 and lands a period later at the same phase and height with v = -g T / 2, so
// g T / 2 = (1 + e) V + e g T / 2: the floor's velocity at impact is
// V = a w cos(phi) = g T (1 - e) / (2 (1 + e)), i.e. cos(phi) = pi (1 - e) / ((1 + e) Gamma)
// with Gamma = a w^2 / g. It exists above Gamma_1 = pi (1 - e) / (1 + e); it is stable for the
// root with the floor decelerating (0 < phi < 90 degrees) up to
// Gamma_2^2 = Gamma_1^2 + (2 (1 + e^2) / (1 + e)^2)^2, where it period-doubles (Luck & Mehta;
// the high-bounce map's Gamma_2^2 = Gamma_1^2 + 1 is close). e = 0.5: Gamma_1 = 1.047,
// Gamma_2 = 1.53 (1.45 high-bounce); Gamma = 1.2 lies well inside, phi = 29.23 degrees.
struct BouncingBall {
  double restitution = 0.5;
  double gamma = 1.2;
  double frequency = 20.0;  // Hz
  double period() const { return 1.0 / frequency; }
  double omega() const { return 2.0 * M_PI * frequency; }
  double amplitude() const { return gamma * kGravity / (omega() * omega()); }
  double impactPhase() const {  // rad
    return std::acos(M_PI * (1.0 - restitution) / ((1.0 + restitution) * gamma));
  }
};

// The user's scene: one 3 mm acrylic sphere in a 20 x 30 x 20 mm cavity shaken vertically,
// no friction, the wall restitution the ball's.
Scene bouncingBallScene(const BouncingBall& ball, double step) {
  Scene s = testing::isolatedScene(1, alphaFromRestitution(ball.restitution));
  s.cavity = CavityGeometry{0.02, 0.03, 0.02, testing::acrylic()};
  s.gravity = Vec3(0.0, -kGravity, 0.0);
  s.excitation.mode = ExcitationMode::Prescribed;
  s.excitation.direction = DriveDirection::Vertical;
  s.excitation.amplitude = ball.amplitude();
  s.excitation.frequency = ball.frequency;
  s.time.step = step;
  return s;
}

// One floor contact: its start and end (s, interpolated between steps).
struct Contact {
  double start = 0.0, end = 0.0;
  double middle() const { return 0.5 * (start + end); }
};

// Starts the ball in flight on the period-1 orbit with 10% less speed than the orbit's
// (an attractor must draw it in) and records every floor contact over `periods` periods.
std::vector<Contact> bounce(const BouncingBall& ball, int periods) {
  // 360 steps a contact: at 2 us (90) where the contact begins between two steps scatters e
  // by about 0.3% a bounce, the phase by 0.4 degrees; at 0.5 us by 0.08 degrees.
  const double r = 0.003, step = 5e-7;
  const Scene user = bouncingBallScene(ball, step);
  const double T = ball.period(), w = ball.omega(), a = ball.amplitude();
  // Left the floor at phase phi one period back; tau later it is at t = 0.
  const double tau = T - ball.impactPhase() / w;
  const double height = a * std::sin(ball.impactPhase()) + 0.5 * kGravity * T * tau -
                        0.5 * kGravity * tau * tau;
  const double speed = 0.9 * (0.5 * kGravity * T - kGravity * tau);
  // Engine frame: x up (the drive), y = L - the user's x.
  World world = testing::worldWith(engineScene(user), {Vec3(r + height, 0.01, 0.01)},
                                   {Vec3(speed, 0.0, 0.0)});
  world.setDrive(CavityDrive::Prescribed);
  const auto gap = [&] { return world.particles().position(0, 0) - world.cavityPosition() - r; };
  std::vector<Contact> contacts;
  double previous = gap();
  const long steps = std::lround(periods * T / step);
  for (long k = 1; k <= steps; ++k) {
    world.step();
    const double now = gap(), t = world.driveTime();
    const double crossing = t - step * now / (now - previous);
    if (previous > 0.0 && now <= 0.0) contacts.push_back(Contact{crossing, 0.0});
    if (previous <= 0.0 && now > 0.0 && !contacts.empty()) contacts.back().end = crossing;
    previous = now;
  }
  return contacts;
}

// After 30 periods (the orbit draws errors in by about sqrt(e) = 0.71 a bounce: 3e-5 of the
// start's 10% left) one contact a period, each a period after the last to 0.1% (a transient
// or a period-doubled orbit would differ by percents), at the closed form's phase within 1
// degree. The contact's middle stands for the ideal instantaneous impact (the Hertz contact
// lasts 1.8e-4 s, 1.3 degrees: its ends would be off by half that); what is left is the
// phase's sensitivity to e (0.7 degrees per 0.5% of e, verify_impact's bound on the
// Hertz-Tsuji wall restitution), the floor's motion and gravity during the contact, and the
// step's scatter. Measured: intervals within 2.8e-4 of T, phases 29.43-29.60 degrees
// against 29.23 (0.37 at worst).
TEST(BouncingBall, PeriodOneOrbitImpactsOnceAPeriodAtTheClosedFormPhase) {
  FloatingPointTraps traps;
  const BouncingBall ball;
  const int transient = 30, measured = 10;
  const std::vector<Contact> contacts = bounce(ball, transient + measured);
  std::vector<Contact> last;
  for (const Contact& c : contacts) {
    if (c.start > transient * ball.period() && c.end > 0.0) last.push_back(c);
  }
  ASSERT_EQ(static_cast<int>(last.size()), measured) << "not one impact a period";
  const double expected = ball.impactPhase() * 180.0 / M_PI;
  double worstPeriod = 0.0, worstPhase = 0.0;
  for (std::size_t k = 0; k < last.size(); ++k) {
    const double turns = last[k].middle() * ball.frequency;
    const double phase = 360.0 * (turns - std::floor(turns));
    worstPhase = std::max(worstPhase, std::abs(phase - expected));
    if (k > 0) {
      const double interval = last[k].middle() - last[k - 1].middle();
      worstPeriod = std::max(worstPeriod, std::abs(interval / ball.period() - 1.0));
    }
  }
  ::testing::Test::RecordProperty("worst_period_error", formatValue(worstPeriod, 3));
  ::testing::Test::RecordProperty("worst_phase_error_degrees", formatValue(worstPhase, 3));
  EXPECT_LT(worstPeriod, 1e-3);
  EXPECT_LT(worstPhase, 1.0) << "expected " << expected << " degrees";
}

// The static equilibrium: a bed at rest on the floor of a primary at rest (base mode, a = 0)
// driven vertically. The spring carries the bed's weight as a preload, so x, measured from
// the static equilibrium, stays at 0: within 1% of the sag m_bed g / k that an uncompensated
// weight would swing it through (to 2 m_bed g / k and back, the primary lightly damped).
// The bed is a layer of 20 spheres apart on the floor: a settled heap slides and rolls on
// (no rolling resistance), knocking the cavity by a third of the sag.
TEST(VerticalBase, BedAtRestLeavesThePrimaryAtItsStaticEquilibrium) {
  FloatingPointTraps traps;
  Scene user = testing::table1Scene(20);
  user.gravity = Vec3(0.0, -kGravity, 0.0);
  user.excitation.direction = DriveDirection::Vertical;
  user.excitation.amplitude = 0.0;
  std::vector<Vec3> positions;  // engine frame: x up, y = L - the user's x
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) {
      positions.emplace_back(0.003, user.cavity.length - (0.009 + 0.01 * i), 0.007 + 0.008 * j);
    }
  }
  World world = testing::worldWith(engineScene(user), positions,
                                   std::vector<Vec3>(positions.size(), Vec3::Zero()));
  const long perSecond = std::lround(1.0 / user.time.step);
  for (long k = 0; k < perSecond / 20; ++k) world.step();  // the floor contacts ring down
  world.setDrive(CavityDrive::Coupled);
  const double sag = world.particles().mass.sum() * kGravity / user.primary.stiffness;
  double worst = 0.0;
  for (long k = 0; k < perSecond / 10; ++k) {  // more than a period of the primary (85 ms)
    world.step();
    worst = std::max(worst, std::abs(world.primary().position));
  }
  ::testing::Test::RecordProperty("worst_x_over_sag", formatValue(worst / sag, 3));
  EXPECT_LT(worst, 0.01 * sag);
}

}  // namespace
}  // namespace granudamp

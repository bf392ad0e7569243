// Energy conservation under the hardest steps: contacts 100 times stiffer than Table 1's (case
// 1) and the conservative limit's drift, falling at second order with the step (case 4).
// Part of the stability suite (`ctest -L stability`, docs/testing.md): hard cases that try to
// break the engine, each within a stated accuracy or stopped with a diagnosis (where, which
// stage, when, what value, and the setting that would work); never silent nonsense.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "case_loader.hpp"
#include "drive_frame.hpp"
#include "hard_cases.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

using nlohmann::json;
using testing::FloatingPointTraps;
using testing::record;
using testing::refusal;
using testing::table1;
using testing::with;

struct Drift {
  double firstHalf = 0.0, secondHalf = 0.0;  // largest |E - E0| / kinetic energy put in
  double whole() const { return std::max(firstHalf, secondHalf); }
};

// A closed elastic, frictionless box (no excitation, no primary damper): its particles stirred
// at 0.3 m/s; |E - E0| sampled every 100 steps.
Drift conservativeDrift(Scene scene, long steps) {
  scene.contact.alpha = 0.0;
  scene.contact.friction = 0.0;
  scene.contact.tangential = TangentialModel::None;
  scene.primary.damping = 0.0;
  scene.excitation.amplitude = 0.0;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  testing::stir(world, 0.3);
  const EnergyState initial = world.energyState();
  Drift drift;
  for (long s = 1; s <= steps; ++s) {
    world.step();
    if (s % 100 == 0) {
      double& worst = 2 * s <= steps ? drift.firstHalf : drift.secondHalf;
      worst = std::max(worst, std::abs(world.energyState().total() - initial.total()) /
                                  initial.translational);
    }
  }
  return drift;
}

// 1. Contacts 100 times stiffer at the Table-1 step: refused before running, naming the step
// that would work; at that step an elastic, frictionless box keeps its energy over 1e6 steps.
// (Measured: 0.31% / 0.40% of the kinetic energy in the two halves at 10 steps a contact,
// 4.7e-5 / 5.1e-5 at 50.)
TEST(StiffContacts, AreRefusedAtTheDefaultStepAndStableAtTheStepNamed) {
  const json stiff = with(table1(), {{"contact.stiffness_particle", 1.0e9},
                                     {"contact.stiffness_wall", 1.3e9},
                                     {"particles.count", 30}});
  const std::string why = refusal(stiff);
  const std::string lead = "/time/step: must be at most ";
  ASSERT_NE(why.find(lead), std::string::npos) << why;
  // The step named, less the rounding of its 6 printed digits.
  const double largest = (1.0 - 1e-5) * std::stod(why.substr(why.find(lead) + lead.size()));
  EXPECT_LT(largest, 2.0e-6);  // the Table-1 step
  EXPECT_NE(why.find("or use \"auto\""), std::string::npos) << why;

  // At the largest step named (10 steps a contact) and at the accurate one (50 steps), an
  // elastic, frictionless box keeps its energy: within 1% and 1e-4 of the kinetic energy put
  // in, with no runaway (the second half's worst no more than 1.5 times the first half's).
  FloatingPointTraps traps;
  for (const auto& [step, bound] : {std::pair{largest, 1e-2}, std::pair{largest / 5.0, 1e-4}}) {
    SCOPED_TRACE(step);
    const Drift drift = conservativeDrift(
        resolveCase(with(stiff, {{"time.step", step}}), "hard.json").scene, 1'000'000);
    EXPECT_LT(drift.whole(), bound);
    EXPECT_LT(drift.secondHalf, 1.5 * drift.firstHalf);
    record("drift_first_half_at_" + formatValue(step, 4), drift.firstHalf);
    record("drift_second_half_at_" + formatValue(step, 4), drift.secondHalf);
  }
}

// 4. alpha = 0, mu = 0, no primary damper: the energy drift stays bounded over 1e6 steps and
// falls as dt^2 (velocity Verlet), measured over the same simulated time (measured: 2.24e-5
// at 1 us, 5.49e-6 at 0.5 us, order 2.03).
TEST(ConservativeLimit, DriftIsBoundedAndFallsAtSecondOrder) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(30);
  scene.time.step = 1.0e-6;
  const double coarse = conservativeDrift(scene, 1'000'000).whole();
  scene.time.step = 0.5e-6;
  const double fine = conservativeDrift(scene, 2'000'000).whole();
  EXPECT_LT(coarse, 1e-4);
  const double order = std::log2(coarse / fine);
  record("drift_1us", coarse);
  record("drift_0.5us", fine);
  EXPECT_GT(order, 1.7) << coarse << " " << fine;
  EXPECT_LT(order, 2.5) << coarse << " " << fine;
}

// 4b. The same box driven vertically: gravity along the moving axis and the spring preloaded
// by the bed's weight (their energies, the bed's height and -P x, enter the balance). The
// drift stays bounded and falls as dt^2: an energy term left out would not fall (measured:
// 9.53e-5 at 1 us, 2.16e-5 at 0.5 us, order 2.14; four times case 4's, the floor and the
// primary carrying the bed's weight).
TEST(ConservativeLimit, VerticalDriftIsBoundedAndFallsAtSecondOrder) {
  FloatingPointTraps traps;
  Scene user = testing::table1Scene(30);
  user.excitation.direction = DriveDirection::Vertical;
  user.time.step = 1.0e-6;
  const double coarse = conservativeDrift(engineScene(user), 1'000'000).whole();
  user.time.step = 0.5e-6;
  const double fine = conservativeDrift(engineScene(user), 2'000'000).whole();
  record("vertical_drift_1us", coarse);
  record("vertical_drift_0.5us", fine);
  EXPECT_LT(coarse, 2e-4);
  const double order = std::log2(coarse / fine);
  EXPECT_GT(order, 1.7) << coarse << " " << fine;
  EXPECT_LT(order, 2.5) << coarse << " " << fine;
}

}  // namespace
}  // namespace granudamp

// The energy ledger closes in every drive with a bed: base, prescribed and force, harmonic and
// random, and the free decay, each horizontal and vertical (vertical: the bed's weight on the
// spring's preload, its energy -P x in the stored energy).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drive_signal.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

struct DriveCase {
  ExcitationMode mode;
  SignalKind signal;
  DriveDirection direction;
};

std::string caseName(const ::testing::TestParamInfo<DriveCase>& info) {
  constexpr const char* kModes[] = {"Base", "Prescribed", "Force", "Free"};
  const DriveCase& c = info.param;
  return std::string(kModes[static_cast<int>(c.mode)]) +
         (c.signal == SignalKind::Random ? "Random" : "Harmonic") +
         (c.direction == DriveDirection::Vertical ? "Vertical" : "Horizontal");
}

// 30 Table-1 spheres settled for 0.05 s, then 0.1 s of the drive: about 1 mm of motion (a 1 mm
// base or cavity at 11.2 Hz; a force of 0.5 N; random bands of 20-60 Hz whose r.m.s. is of
// that order; a release from 2 mm).
Scene driveScene(const DriveCase& c) {
  Scene scene = testing::table1Scene(30);
  scene.excitation.mode = c.mode;
  scene.excitation.signal = c.signal;
  scene.excitation.direction = c.direction;
  scene.excitation.forceAmplitude = 0.5;
  scene.primary.initialDisplacement = c.mode == ExcitationMode::Free ? 2.0e-3 : 0.0;
  scene.time.settle = 0.05;
  scene.time.duration = 0.1;
  scene.time.window = 0.09;
  const double level = c.mode == ExcitationMode::Force ? 6.0e-3 : 6.0;
  scene.excitation.random = RandomDrive{level, 20.0, 60.0, 3, randomSignalPeriod(0.1), 0.025,
                                        1.0 / 1024.0};
  return scene;
}

// Horizontal: verify_energy's balance at the same 2 us step with a bed of 100 (measured 3e-6
// against its bound 1e-4): the residual is the integrator's error in the Hertz springs,
// whatever moves the cavity, so the same bound (measured at most 3.4e-5, a prescribed cavity).
// Vertical: the bed rests on a floor moving along its normal, so its contacts' springs work
// every step; their error is 2.4e-8 J over the 0.1 s in every mode (settling alone leaves
// 3e-9), 1e-4 to 4e-4 of the small work a prescribed cavity or a random force puts in. Not a
// term missing from the ledger: halving the step divides it by 3 to 4.4 (measured), the dt^2
// order verify_energy asks for; so 1e-3 and that order.
class DriveLedger : public ::testing::TestWithParam<DriveCase> {};

TEST_P(DriveLedger, BalanceClosesWithABed) {
  FloatingPointTraps traps;
  Scene scene = driveScene(GetParam());
  const RunResult r = runSimulation(scene);
  const bool vertical = scene.excitation.direction == DriveDirection::Vertical;
  EXPECT_LT(r.balance.relativeError, vertical ? 1e-3 : 1e-4);
  EXPECT_EQ(r.particlesOutside, 0);
  // The bed took part: its contacts dissipated a share of what moved.
  EXPECT_GT(r.ledger.normalDamping + r.ledger.friction, 0.01 * r.balance.dissipated);
  if (scene.excitation.mode == ExcitationMode::Free) {
    EXPECT_EQ(r.balance.workIn, 0.0);
  } else {
    EXPECT_GT(r.balance.workIn, 0.0);
  }
  if (scene.excitation.mode == ExcitationMode::Force) {
    EXPECT_EQ(r.ledger.supportWork, 0.0);
  }
  if (!vertical) return;
  scene.time.step /= 2.0;
  const RunResult fine = runSimulation(scene);
  EXPECT_GT(std::log2(std::abs(r.balance.residual / fine.balance.residual)), 1.5);
}

std::vector<DriveCase> everyDrive() {
  std::vector<DriveCase> cases;
  for (const DriveDirection direction : {DriveDirection::Horizontal, DriveDirection::Vertical}) {
    for (const ExcitationMode mode : {ExcitationMode::Base, ExcitationMode::Force}) {
      for (const SignalKind signal : {SignalKind::Harmonic, SignalKind::Random}) {
        cases.push_back({mode, signal, direction});
      }
    }
    cases.push_back({ExcitationMode::Prescribed, SignalKind::Harmonic, direction});
    cases.push_back({ExcitationMode::Free, SignalKind::Harmonic, direction});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryDrive, DriveLedger, ::testing::ValuesIn(everyDrive()), caseName);

// A random prescribed cavity's s(0) is not 0: started at X = 0 (as it once was), the first
// step moved the walls by s(dt), 0.21 mm in 2 us (107 m/s), into the settled bed, and the
// balance opened by 13% (horizontal) and 10% (vertical). It now starts at s(0).
INSTANTIATE_TEST_SUITE_P(
    PrescribedRandom, DriveLedger,
    ::testing::Values(
        DriveCase{ExcitationMode::Prescribed, SignalKind::Random, DriveDirection::Horizontal},
        DriveCase{ExcitationMode::Prescribed, SignalKind::Random, DriveDirection::Vertical}),
    caseName);

// A structure of two modes (the cantilever's, docs/structures.md) carrying the same bed: the
// modes' ledger (support work through each mode and on the walls' rigid share, each damper,
// the force's work on sum p dq) closes as the one mode's, at the same bounds. Measured:
// 2.5e-6, 6e-8 and 3.3e-6 horizontal (base, force, random), 3.1e-6 vertical; the rigid share's
// work left out opens base, random and vertical to 1e-3, 8e-3 and 2.3e-3 (a force moves no base).
class ModalLedger : public ::testing::TestWithParam<DriveCase> {};

TEST_P(ModalLedger, BalanceClosesWithABed) {
  FloatingPointTraps traps;
  Scene scene = driveScene(GetParam());
  scene.primary = testing::cantileverModes();
  const RunResult r = runSimulation(scene);
  EXPECT_LT(r.balance.relativeError,
            scene.excitation.direction == DriveDirection::Vertical ? 1e-3 : 1e-4);
  EXPECT_EQ(r.particlesOutside, 0);
  EXPECT_GT(r.ledger.normalDamping + r.ledger.friction, 0.01 * r.balance.dissipated);
  EXPECT_GT(r.balance.workIn, 0.0);
  EXPECT_GT(r.ledger.primaryDamping, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    TwoModes, ModalLedger,
    ::testing::Values(
        DriveCase{ExcitationMode::Base, SignalKind::Harmonic, DriveDirection::Horizontal},
        DriveCase{ExcitationMode::Force, SignalKind::Harmonic, DriveDirection::Horizontal},
        DriveCase{ExcitationMode::Base, SignalKind::Random, DriveDirection::Horizontal},
        DriveCase{ExcitationMode::Base, SignalKind::Harmonic, DriveDirection::Vertical}),
    caseName);

}  // namespace
}  // namespace granudamp

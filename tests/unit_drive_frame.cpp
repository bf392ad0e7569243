// A vertical drive as the user sees it: the engine runs the cavity turned a quarter turn, and
// what it reports (the walls a run touched, the wall a diagnosis names) is in the user's
// frame, where the floor is y = 0.
#include <gtest/gtest.h>

#include <string>

#include "drive_frame.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"
#include "simulation_error.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

// One 3 mm sphere in the 0.1 m cavity, under gravity, the cavity held still.
Scene verticalScene() {
  Scene s = testing::isolatedScene(1, 0.3);
  s.gravity = Vec3(0.0, -9.81, 0.0);
  s.excitation.direction = DriveDirection::Vertical;
  s.time.step = 2e-6;
  return s;
}

TEST(DriveFrame, TurnsTheEngineFrameBackAQuarterTurn) {
  const DriveFrame frame(DriveDirection::Vertical, 0.058);
  EXPECT_TRUE(frame.position(Vec3(0.01, 0.008, 0.02)).isApprox(Vec3(0.05, 0.01, 0.02)));
  EXPECT_TRUE(frame.vector(Vec3(1.0, 2.0, 3.0)).isApprox(Vec3(-2.0, 1.0, 3.0)));
  EXPECT_EQ(frame.wall(0), 2);  // the engine's -x: the floor
  EXPECT_EQ(frame.wallMask(1u << 0 | 1u << 2), 1u << 2 | 1u << 1);
  EXPECT_DOUBLE_EQ(frame.heightAboveFloor(Vec3(0.004, 0.03, 0.0), 0.001), 0.003);
  const DriveFrame same(DriveDirection::Horizontal, 0.058);
  EXPECT_DOUBLE_EQ(same.heightAboveFloor(Vec3(0.004, 0.03, 0.0), 0.001), 0.03);
  EXPECT_EQ(same.wallMask(0b101101u), 0b101101u);
}

// A sphere that falls and comes to rest touches the floor and nothing else: result.json's
// walls_touched says "y=0 (floor)" (bit 2), not the engine's -x ("x=0", bit 0).
TEST(VerticalDrive, ASettlingSphereTouchesTheUsersFloorOnly) {
  FloatingPointTraps traps;
  Scene scene = verticalScene();
  scene.time.settle = 0.15;
  scene.time.duration = 0.1;
  scene.time.window = 0.05;
  const RunResult r = runSimulation(scene);
  EXPECT_EQ(r.active.wallsTouched, 1u << 2);
}

// An overlap planted past the limit names the user's wall: the engine's -x wall is the floor,
// its -y wall (the user's x = L) the right wall.
TEST(VerticalDrive, ADiagnosisNamesTheUsersWall) {
  FloatingPointTraps traps;
  const Scene engine = engineScene(verticalScene());
  const double r = 0.003;
  const auto diagnosedAt = [&](const Vec3& position) -> std::string {
    World world = testing::worldWith(engine, {position}, {Vec3::Zero()});
    try {
      world.step();
    } catch (const SimulationError& e) {
      return e.diagnosis().where;
    }
    return "no diagnosis";
  };
  EXPECT_EQ(diagnosedAt(Vec3(0.5 * r, 0.05, 0.05)), "contact 0-floor (y = 0)");
  EXPECT_EQ(diagnosedAt(Vec3(0.05, 0.5 * r, 0.05)), "contact 0-right wall (x = L)");
}

}  // namespace
}  // namespace granudamp

// A vertical drive's trajectory and frames are in the user's frame: the bed rests on the floor
// at the bottom of a side view (the engine, which runs the cavity turned, has it against its
// -x wall), the cavity moves up and down, and the files name the drive's direction.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "drive_frame.hpp"
#include "frame_renderer.hpp"
#include "offscreen_context.hpp"
#include "scene_builders.hpp"
#include "trajectory_file.hpp"
#include "trajectory_renderer.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;

constexpr int kBed = 10;

// Ten Table-1 spheres apart in two rows on the floor (along x), at rest, then
// shaken up and down at a = 1 mm, 11.2 Hz (0.5 g: they ride the floor), recorded every
// 4.5 ms for a period. Placed by hand: a settled heap takes seconds to stop bouncing.
void recordVerticalRun(const fs::path& dir) {
  Scene user = testing::table1Scene(kBed);
  user.gravity = Vec3(0.0, -9.81, 0.0);
  user.excitation.mode = ExcitationMode::Prescribed;
  user.excitation.direction = DriveDirection::Vertical;
  std::vector<Vec3> positions;  // engine frame: x up, y = L - the user's x
  for (int i = 0; i < kBed; ++i) {
    positions.emplace_back(0.003, user.cavity.length - (0.007 + 0.011 * (i / 2)),
                           i % 2 == 0 ? 0.012 : 0.026);
  }
  World world = testing::worldWith(engineScene(user), positions,
                                   std::vector<Vec3>(positions.size(), Vec3::Zero()));
  world.trackOrientation(true);
  for (int s = 0; s < 10'000; ++s) world.step();  // the floor contacts ring down
  world.setDrive(CavityDrive::Prescribed);
  // The floor starts at a w: the bed with it, or the jump would make it hop.
  world.shiftParticleVelocities(2.0 * M_PI * user.excitation.frequency * user.excitation.amplitude);
  TrajectoryWriter writer(dir.string(), user);
  for (int f = 0; f < 20; ++f) {
    for (int s = 0; s < 2250; ++s) world.step();
    writer.append(world);
  }
  writer.finish();
}

// The box around the pixels of the contact colouring's "on the floor" orange (within 8
// degrees in RGB), and how many there are.
struct PixelBox {
  int top = 1 << 30, bottom = -1, left = 1 << 30, right = -1, count = 0;
};
PixelBox orangePixels(const Image& image) {
  const Eigen::Vector3f orange = Eigen::Vector3f(0.95f, 0.55f, 0.15f).normalized();
  const float within = std::cos(8.0f * static_cast<float>(M_PI) / 180.0f);
  PixelBox box;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (orange.dot(Eigen::Vector3f(p[0], p[1], p[2]).normalized()) <= within) continue;
      ++box.count;
      box.top = std::min(box.top, y);
      box.bottom = std::max(box.bottom, y);
      box.left = std::min(box.left, x);
      box.right = std::max(box.right, x);
    }
  }
  return box;
}

// The image row of height y (m) at mid-length in frame 0's side view, framed as the painter
// frames the sequence (the cavity over its motion range along y) in the part of the frame
// above the trace strip.
float sideViewRow(const Trajectory& t, double y) {
  FrameScene framing;
  framing.length = t.length;
  framing.height = t.height;
  framing.width = t.width;
  framing.driveAxis = 1;
  for (const TrajectoryFrame& f : t.frames) {
    framing.motionMin = std::min(framing.motionMin, f.cavityDisplacement);
    framing.motionMax = std::max(framing.motionMax, f.cavityDisplacement);
  }
  const FrameLayout layout = frameLayout(320, 180, true);
  const Camera camera =
      frameCamera(framing, ViewChoice::Side, 320, static_cast<int>(layout.scene.height()));
  const Eigen::Vector3f point(0.5f * static_cast<float>(t.length), static_cast<float>(y), 0.0f);
  return projectToPixel(camera, point, 320, static_cast<int>(layout.scene.height())).y();
}

TEST(VerticalTrajectory, BedRestsOnTheFloorAtTheBottomOfTheSideView) {
  const fs::path dir = fs::temp_directory_path() / "granudamp-render-vertical";
  fs::remove_all(dir);
  fs::create_directories(dir);
  recordVerticalRun(dir);
  const Trajectory t = readTrajectory(dir.string());
  EXPECT_EQ(t.direction, DriveDirection::Vertical);
  EXPECT_EQ(t.mode, ExcitationMode::Prescribed);
  double lowest = 1.0, highest = -1.0;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    lowest = std::min(lowest, t.frames[k].cavityDisplacement);
    highest = std::max(highest, t.frames[k].cavityDisplacement);
    EXPECT_EQ(t.frames[k].floorContacts, kBed) << "frame " << k;
    // Every centre sits a radius above the moving floor, inside the cavity's length.
    for (int i = 0; i < kBed; ++i) {
      const float* r = t.frameRecords(k) + static_cast<std::size_t>(i) * kFloatsPerParticle;
      EXPECT_NEAR(r[1] - t.floorHeight(k), 0.003, 2e-4) << "frame " << k << " particle " << i;
      EXPECT_GT(r[0], 0.0f);
      EXPECT_LT(r[0], t.length);
    }
  }
  EXPECT_NEAR(highest - lowest, 2e-3, 1e-4);  // the cavity moved through 2a along y

  RenderSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.view = ViewChoice::Side;
  settings.colour = ColourChoice::Contact;
  settings.contactSheet = false;
  const auto context = OffscreenContext::create();
  renderTrajectory(dir.string(), (dir / "frames").string(), settings);
  std::ifstream index(dir / "frames" / "frames.json");
  EXPECT_EQ(nlohmann::json::parse(index)["direction"], "vertical");
  const PixelBox bed = orangePixels(readPng((dir / "frames" / "frame_0000.png").string()));
  ASSERT_GT(bed.count, 200) << "no bed on the floor";
  // On the floor (the spheres' shaded rims are not orange), all of it in the lower half of
  // the cavity, a layer along the floor and not a column up a wall.
  EXPECT_NEAR(bed.bottom, sideViewRow(t, t.floorHeight(0)), 4.0);
  EXPECT_GT(bed.top, sideViewRow(t, t.floorHeight(0) + 0.5 * t.height));
  EXPECT_GT(bed.right - bed.left, 3 * (bed.bottom - bed.top));
  fs::remove_all(dir);
}

// A version-1 index (before drives had a direction: "cavity_x", "cavity_v", no direction) is
// still read, as a horizontal drive.
TEST(VerticalTrajectory, VersionOneIndexesReadAsHorizontal) {
  const fs::path dir = fs::temp_directory_path() / "granudamp-render-version-one";
  fs::remove_all(dir);
  fs::create_directories(dir);
  recordVerticalRun(dir);
  nlohmann::json index = nlohmann::json::parse(std::ifstream(dir / "trajectory.json"));
  index["version"] = 1;
  index["excitation"].erase("direction");
  for (nlohmann::json& f : index["frames"]) {
    f["cavity_x"] = f["cavity_displacement"];
    f["cavity_v"] = f["cavity_velocity"];
    f.erase("cavity_displacement");
    f.erase("cavity_velocity");
  }
  std::ofstream(dir / "trajectory.json") << index.dump();
  const Trajectory t = readTrajectory(dir.string(), false);
  EXPECT_EQ(t.direction, DriveDirection::Horizontal);
  EXPECT_EQ(t.frames.back().cavityDisplacement, index["frames"].back()["cavity_x"].get<double>());
  EXPECT_EQ(t.frames.back().cavityVelocity, index["frames"].back()["cavity_v"].get<double>());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace granudamp

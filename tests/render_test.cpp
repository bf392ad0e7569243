// The renderer headless: known positions land where the camera says, in their colours; the
// background stays clear; PNGs decode; a golden image within a pixel tolerance; trajectories
// round-trip; bad inputs give clear errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "frame_renderer.hpp"
#include "offscreen_context.hpp"
#include "placement.hpp"
#include "case_schema.hpp"
#include "contact_sheet.hpp"
#include "marker_pixels.hpp"
#include "render_builders.hpp"
#include "scene_builders.hpp"
#include "timeseries_file.hpp"
#include "trajectory_file.hpp"
#include "trajectory_renderer.hpp"

namespace granudamp {
namespace {

namespace fs = std::filesystem;

std::string fileText(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = OffscreenContext::create(); }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granudamp-render-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::unique_ptr<OffscreenContext> context_;
  fs::path dir_;
};
std::unique_ptr<OffscreenContext> Render::context_;

using testing::Spheres;

// Three particles in pure red, green and blue; green nearer the front wall (z = W).
Spheres threeSpheres() {
  return Spheres{{0.012f, 0.004f, 0.019f, 0.029f, 0.019f, 0.030f, 0.046f, 0.030f, 0.019f},
                 {0.003f, 0.004f, 0.005f},
                 {1, 0, 0, 0, 1, 0, 0, 0, 1},
                 {}};
}

TEST_F(Render, KnownPositionsShowTheirColoursAndTheBackgroundStaysClear) {
  const Spheres spheres = threeSpheres();
  for (const ViewChoice view : {ViewChoice::Side, ViewChoice::Top, ViewChoice::Perspective}) {
    FrameRenderer renderer(320, 180, view);
    const FrameScene scene = spheres.scene();
    const Image image = renderer.render(scene);
    ASSERT_EQ(image.width, 320);
    ASSERT_EQ(image.height, 180);
    const Camera camera = frameCamera(scene, view, 320, 180);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3f centre(spheres.positions[3 * i], spheres.positions[3 * i + 1],
                                   spheres.positions[3 * i + 2]);
      const Eigen::Vector2f px = projectToPixel(camera, centre, 320, 180);
      const std::uint8_t* p = image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
      // The lit colour keeps its hue: its own channel leads the others clearly.
      for (int c = 0; c < 3; ++c) {
        if (c == i) continue;
        EXPECT_GT(p[i], p[c] + 60) << "view " << static_cast<int>(view) << " sphere " << i;
      }
    }
    // Where the views put things, independently of the projection code: x grows to the
    // right in every view; y grows upwards in the side view; in the top view (looking
    // down) z grows towards the bottom of the image.
    const auto pixelOf = [&](int i) {
      return projectToPixel(camera, Eigen::Vector3f(spheres.positions[3 * i], spheres.positions[3 * i + 1],
                                                    spheres.positions[3 * i + 2]), 320, 180);
    };
    EXPECT_LT(pixelOf(0).x(), pixelOf(2).x());
    if (view == ViewChoice::Side) {
      EXPECT_GT(pixelOf(0).y(), pixelOf(2).y());
    }
    if (view == ViewChoice::Top) {
      EXPECT_GT(pixelOf(1).y(), pixelOf(0).y());
    }
    // The top-left corner holds text; the bottom-right corner is background.
    const std::uint8_t* corner = image.pixel(318, 178);
    EXPECT_EQ(corner[0], 247);
    EXPECT_EQ(corner[1], 247);
    EXPECT_EQ(corner[2], 245);
    EXPECT_EQ(corner[3], 255);
  }
}

// The rotation band is a great circle around the body's x axis. Seen from the front (side
// view), the centre of a sphere shows the band when the body's x axis lies in the image
// plane, and not when it points at the camera; the orientation used would show the band in
// the wrong place if the quaternion were applied the wrong way round.
TEST_F(Render, RotationBandFollowsTheOrientation) {
  const Eigen::Vector3f facing(0, 0, 1);  // lab normal at the centre in the side view
  const float quarter = static_cast<float>(M_PI / 2);
  const Eigen::Quaternionf banded =
      Eigen::Quaternionf(Eigen::AngleAxisf(-quarter, Eigen::Vector3f::UnitY())) *
      Eigen::Quaternionf(Eigen::AngleAxisf(-quarter, Eigen::Vector3f::UnitZ()));
  const Eigen::Quaternionf clear(Eigen::AngleAxisf(quarter, Eigen::Vector3f::UnitY()));
  ASSERT_LT(std::abs((banded.conjugate() * facing).x()), 0.05f);  // body x of the centre
  ASSERT_GT(std::abs((banded * facing).x()), 0.9f);               // the wrong way round
  ASSERT_GT(std::abs((clear.conjugate() * facing).x()), 0.9f);
  Spheres one{{0.029f, 0.019f, 0.019f}, {0.008f}, {0.9f, 0.9f, 0.9f}, {}};
  FrameRenderer renderer(320, 180, ViewChoice::Side);
  const auto centreBrightness = [&](const Eigen::Quaternionf& q) {
    const std::vector<float> orientation{q.w(), q.x(), q.y(), q.z()};
    FrameScene s = one.scene();
    s.orientations = orientation.data();
    const Image image = renderer.render(s);
    const Eigen::Vector2f px = projectToPixel(frameCamera(s, ViewChoice::Side, 320, 180),
                                              Eigen::Vector3f(0.029f, 0.019f, 0.019f), 320, 180);
    return static_cast<int>(image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()))[0]);
  };
  EXPECT_LT(centreBrightness(banded), 0.6 * centreBrightness(clear));
}

TEST_F(Render, PngRoundTripsExactly) {
  const Spheres spheres = threeSpheres();
  FrameRenderer renderer(200, 120, ViewChoice::Perspective);
  const Image image = renderer.render(spheres.scene());
  const std::string path = (dir_ / "frame.png").string();
  writePng(path, image);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, 200);
  EXPECT_EQ(back.height, 120);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_THROW(readPng((dir_ / "absent.png").string()), RenderError);
  std::ofstream(dir_ / "broken.png") << "not a png";
  EXPECT_THROW(readPng((dir_ / "broken.png").string()), RenderError);
}

// A fixed 320x180 scene in each view against tests/golden/: llvmpipe versions may differ
// slightly, so at most 0.5% of pixels may differ by more than 12 levels.
// GRANUDAMP_UPDATE_GOLDEN=1 rewrites the goldens on purpose; on failure the actual image is
// kept beside the build.
TEST_F(Render, MatchesTheGoldenImages) {
  const Spheres spheres = testing::placedBed(120, false);
  FrameScene s = spheres.scene();
  s.lines = {"t = 1.0000 s   phase 90 deg"};
  s.colourBar = ColourBar{true, 0.0f, 1.0f, "speed (m/s)"};
  const std::pair<ViewChoice, const char*> views[] = {
      {ViewChoice::Perspective, "perspective"}, {ViewChoice::Side, "side"}, {ViewChoice::Top, "top"}};
  for (const auto& [view, name] : views) {
    FrameRenderer renderer(320, 180, view);
    const Image image = renderer.render(s);
    const std::string file = std::string(name) + "_320x180.png";
    const std::string golden = std::string(GRANUDAMP_GOLDEN) + "/" + file;
    if (std::getenv("GRANUDAMP_UPDATE_GOLDEN")) writePng(golden, image);
    const Image expected = readPng(golden);
    ASSERT_EQ(expected.width, image.width);
    ASSERT_EQ(expected.height, image.height);
    std::size_t differing = 0;
    for (std::size_t k = 0; k < image.rgba.size(); k += 4) {
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(image.rgba[k + c] - expected.rgba[k + c]));
      }
      differing += worst > 12;
    }
    const double fraction = static_cast<double>(differing) / (320.0 * 180.0);
    if (fraction >= 0.005) writePng("render_test_actual_" + file, image);
    EXPECT_LT(fraction, 0.005) << name;
  }
}

TEST_F(Render, TrajectoryRoundTripsAndRendersFramesAndSheet) {
  Scene scene = testing::isolatedScene(5, 0.077, 0.5);
  scene.cavity = CavityGeometry{0.058, 0.038, 0.038, testing::acrylic()};
  scene.gravity = Vec3(0, -9.81, 0);
  scene.time.step = 2e-6;
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.amplitude = 2e-3;
  scene.excitation.frequency = 11.2;
  World world(scene, placeParticles(scene));
  world.trackOrientation(true);
  world.setDrive(CavityDrive::Prescribed);
  TrajectoryWriter writer(dir_.string(), scene);
  for (int f = 0; f < 12; ++f) {
    for (int s = 0; s < 3000; ++s) world.step();
    writer.append(world);
  }
  writer.finish();
  const Trajectory t = readTrajectory(dir_.string());
  ASSERT_EQ(t.frames.size(), 12u);
  ASSERT_EQ(t.particleCount, 5);
  EXPECT_NEAR(t.frames.back().time, 12 * 3000 * 2e-6, 1e-12);
  EXPECT_FLOAT_EQ(t.frameRecords(11)[1], static_cast<float>(world.particles().position(1, 0)));
  // All five rest on the floor: their centres are within 1.05 r of it; of those, the ones
  // pressing into it at this instant are counted as the world says (the shaking may lift some).
  EXPECT_EQ(t.frames.back().floorContacts, 5);
  int pressing = 0;
  for (int i = 0; i < 5; ++i) {
    pressing += static_cast<float>(world.particles().position(1, i)) <
                static_cast<float>(world.particles().radius[i]);
  }
  EXPECT_EQ(t.frames.back().floorOverlaps, pressing);

  RenderSettings settings;
  settings.width = 160;
  settings.height = 90;
  settings.vtk = true;
  const fs::path out = dir_ / "frames";
  const RenderSummary summary = renderTrajectory(dir_.string(), out.string(), settings);
  EXPECT_EQ(summary.frames, 12);
  EXPECT_EQ(readPng((out / "frame_0011.png").string()).width, 160);
  // The sheet as frames.json describes it: tiles half the frames' width.
  const Image sheet = readPng((out / "contact_sheet.png").string());
  const nlohmann::json described =
      nlohmann::json::parse(fileText(out / "frames.json"))["contact_sheet"];
  EXPECT_EQ(sheet.width, described["width"].get<int>());
  EXPECT_EQ(sheet.height, described["height"].get<int>());
  ASSERT_FALSE(described["tiles"].empty());
  const nlohmann::json& corners = described["tiles"][0]["scene"];
  EXPECT_EQ(corners[2].get<float>() - corners[0].get<float>(), 80.0f);
  // The VTK series: a collection of both parts at every frame; a frame's points are the
  // trajectory's positions, with its radius, velocity and orientation arrays.
  const std::string collection = fileText(out / "vtk" / "trajectory.pvd");
  int dataSets = 0;
  for (std::size_t at = 0; (at = collection.find("<DataSet ", at)) != std::string::npos; ++at) {
    ++dataSets;
  }
  EXPECT_EQ(dataSets, 2 * 12);
  EXPECT_NE(collection.find("file=\"particles_0011.vtp\""), std::string::npos);
  const std::string particles = fileText(out / "vtk" / "particles_0011.vtp");
  EXPECT_NE(particles.find("NumberOfPoints=\"5\""), std::string::npos);
  for (const char* array : {"Name=\"radius\"", "Name=\"velocity\"", "Name=\"orientation\""}) {
    EXPECT_NE(particles.find(array), std::string::npos) << array;
  }
  std::istringstream points(particles.substr(particles.find("format=\"ascii\">\n") + 16));
  float x = 0.0f, y = 0.0f, z = 0.0f;
  points >> x >> y >> z;
  const float* first = t.frameRecords(11);
  EXPECT_NEAR(x, first[0], 1e-5f * std::abs(first[0]));
  EXPECT_NEAR(y, first[1], 1e-5f * std::abs(first[1]));
  EXPECT_NEAR(z, first[2], 1e-5f * std::abs(first[2]));
  EXPECT_NE(fileText(out / "vtk" / "cavity_0011.vtp").find("NumberOfPoints=\"8\""),
            std::string::npos);
  std::ifstream index(out / "frames.json");
  EXPECT_EQ(nlohmann::json::parse(index)["frames"].size(), 12u);
}

// A trajectory made by hand: one sphere on the floor of the Table-1 cavity, which moves as
// X = a sin(w t + 0.7) along the drive (a = 1 mm, f = 10 Hz), `count` frames at `perPeriod` a
// period ending at t = 3.375 periods (phase 135 degrees, so that the last period's phases wrap).
constexpr double kHandAmplitude = 1e-3, kHandFrequency = 10.0;
double handDisplacement(double t) {
  return kHandAmplitude * std::sin(2.0 * M_PI * kHandFrequency * t + 0.7);
}
Trajectory handTrajectory(int perPeriod, int count, DriveDirection direction) {
  Trajectory t;
  t.particleCount = 1;
  t.radii = {0.003f};
  t.length = 0.058;
  t.height = 0.038;
  t.width = 0.038;
  t.mode = ExcitationMode::Prescribed;
  t.direction = direction;
  t.amplitude = kHandAmplitude;
  t.frequency = kHandFrequency;
  const double period = 1.0 / kHandFrequency, end = 3.375 * period;
  for (int k = 0; k < count; ++k) {
    TrajectoryFrame f;
    f.time = end - (count - 1 - k) * period / perPeriod;
    const double turns = kHandFrequency * f.time;
    f.phase = 360.0 * (turns - std::floor(turns));
    f.cavityDisplacement = handDisplacement(f.time);
    f.floorContacts = 1;
    t.frames.push_back(f);
    const float floor = static_cast<float>(t.floorHeight(t.frames.size() - 1));
    t.records.insert(t.records.end(), {0.029f, floor + 0.003f, 0.019f, 1, 0, 0, 0, 0, 0, 0});
  }
  return t;
}

// Writes `t` as trajectory.json and .bin, as TrajectoryWriter lays them out.
void writeTrajectory(const fs::path& dir, const Trajectory& t) {
  nlohmann::json frames = nlohmann::json::array();
  for (const TrajectoryFrame& f : t.frames) {
    frames.push_back({{"time", f.time},
                      {"phase_degrees", f.phase},
                      {"cavity_displacement", f.cavityDisplacement},
                      {"cavity_velocity", 0.0},
                      {"floor_contacts", f.floorContacts},
                      {"floor_overlaps", 0}});
  }
  const nlohmann::json index = {
      {"format", "granudamp-trajectory"},
      {"version", kTrajectoryVersion},
      {"particle_count", t.particleCount},
      {"radii", t.radii},
      {"cavity", {{"length", t.length}, {"height", t.height}, {"width", t.width}}},
      {"excitation",
       {{"mode", "prescribed"},
        {"direction", nameOf(kDriveDirections, t.direction)},
        {"amplitude", t.amplitude},
        {"frequency", t.frequency}}},
      {"frames", frames}};
  std::ofstream(dir / "trajectory.json") << index.dump(1);
  std::ofstream(dir / "trajectory.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(t.records.data()),
             static_cast<std::streamsize>(t.records.size() * sizeof(float)));
}

// The sheet's tiles: eight instants of the last recorded period, 1/8 of it apart, ending at
// the last frame, in time order (not in phase order, which wraps within the period).
TEST(ContactSheet, TilesAreTheLastPeriodInTimeOrder) {
  const double period = 1.0 / kHandFrequency;
  for (const int perPeriod : {24, 8, 10}) {
    SCOPED_TRACE(perPeriod);
    const Trajectory t = handTrajectory(perPeriod, 3 * perPeriod, DriveDirection::Horizontal);
    const std::vector<std::size_t> tiles = contactSheetFrames(t);
    ASSERT_EQ(tiles.size(), 8u);
    EXPECT_EQ(tiles.back(), t.frames.size() - 1);
    EXPECT_GT(t.frames[tiles.front()].time, t.frames.back().time - period);
    for (std::size_t i = 1; i < tiles.size(); ++i) {
      const double step = t.frames[tiles[i]].time - t.frames[tiles[i - 1]].time;
      // The frames nearest instants P/8 apart (each within half a frame's interval of its
      // instant): exactly that at 24 and 8 frames a period.
      const double within = perPeriod % 8 == 0 ? 1e-9 : period / perPeriod + 1e-9;
      EXPECT_NEAR(step, period / 8, within) << i;
    }
    EXPECT_GT(t.frames[tiles.front()].phase, t.frames[tiles.back()].phase);
  }
  // Five frames, 1/24 of a period apart: the instants within them fall on frames 0 (every
  // instant before the recording), 1 and 4, each once.
  EXPECT_EQ(contactSheetFrames(handTrajectory(24, 5, DriveDirection::Horizontal)),
            (std::vector<std::size_t>{0, 1, 4}));
}

// Each tile's gauge marks the cavity's displacement at that tile's frame against the largest
// displacement recorded: under the tile along x for a horizontal drive (+ to the right),
// beside it along y for a vertical one (+ up).
TEST_F(Render, ContactSheetGaugesMarkEachTilesDisplacement) {
  for (const DriveDirection direction : {DriveDirection::Horizontal, DriveDirection::Vertical}) {
    const bool vertical = direction == DriveDirection::Vertical;
    SCOPED_TRACE(vertical ? "vertical" : "horizontal");
    const fs::path run = dir_ / (vertical ? "vertical" : "horizontal");
    fs::create_directories(run);
    const Trajectory t = handTrajectory(24, 24, direction);  // one period
    writeTrajectory(run, t);
    RenderSettings settings;
    settings.width = 320;
    settings.height = 180;
    settings.view = ViewChoice::Side;
    settings.colour = ColourChoice::Contact;
    renderTrajectory(run.string(), (run / "frames").string(), settings);
    const Image sheet = readPng((run / "frames" / "contact_sheet.png").string());
    const nlohmann::json described =
        nlohmann::json::parse(fileText(run / "frames" / "frames.json"))["contact_sheet"];
    double largest = 0.0;
    for (const TrajectoryFrame& f : t.frames) {
      largest = std::max(largest, std::abs(f.cavityDisplacement));
    }
    const double amplitude = described["amplitude"].get<double>();
    EXPECT_DOUBLE_EQ(amplitude, largest);  // no time series here: the frames'
    ASSERT_EQ(described["tiles"].size(), 8u);
    for (const nlohmann::json& tile : described["tiles"]) {
      const double x = t.frames[tile["frame"].get<std::size_t>()].cavityDisplacement;
      const std::vector<float> g = tile["gauge"].get<std::vector<float>>();
      // Around the gauge, a few pixels beyond it for the marker's width.
      const testing::RedPixels marker =
          testing::redPixelsIn(sheet, static_cast<int>(g[0]) - 4, static_cast<int>(g[1]) - 4,
                               static_cast<int>(g[2]) + 4, static_cast<int>(g[3]) + 4);
      ASSERT_GT(marker.count, 3) << tile.dump();
      const double share = 0.5 * (x / amplitude + 1.0);  // 0 at -amplitude, 1 at +amplitude
      if (vertical) {
        EXPECT_NEAR(marker.row, g[3] - share * (g[3] - g[1]), 1.0) << "x = " << x;
      } else {
        EXPECT_NEAR(marker.column, g[0] + share * (g[2] - g[0]), 1.0) << "x = " << x;
      }
    }
  }
}

// The strip under every frame plots the cavity's displacement from the run's timeseries.csv
// (+ up), its cursor at the frame's time; a time series that does not pass through the
// frames (another run's) is not used, the frames' own displacements are.
TEST_F(Render, FramesTraceTheDisplacementWithACursorAtTheirTime) {
  const Trajectory t = handTrajectory(16, 32, DriveDirection::Horizontal);
  writeTrajectory(dir_, t);
  const auto writeSeries = [&](double shift) {
    std::ofstream series(dir_ / "timeseries.csv");
    series.precision(9);  // as TimeSeriesWriter writes them
    series << kTimeSeriesHeader << "\n";
    // 48 rows a period, none at the first or last frame's time, one beyond the last.
    const double interval = 1.0 / (48 * kHandFrequency);
    for (double row = interval / 3; row < t.frames.back().time + interval; row += interval) {
      series << row << "," << handDisplacement(row + shift) << ",0,0,0,0,0,0,0,0\n";
    }
  };
  writeSeries(0.0);
  RenderSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.view = ViewChoice::Side;
  settings.colour = ColourChoice::Contact;
  settings.contactSheet = false;
  const fs::path out = dir_ / "frames";
  renderTrajectory(dir_.string(), out.string(), settings);
  const nlohmann::json index = nlohmann::json::parse(fileText(out / "frames.json"));
  const nlohmann::json& trace = index["trace"];
  EXPECT_EQ(trace["source"], "timeseries.csv");
  EXPECT_GT(trace["samples"].get<int>(), 2 * 32);  // 48 rows a period against 16 frames
  const std::vector<float> plot = trace["plot"].get<std::vector<float>>();
  const double t0 = t.frames.front().time, t1 = t.frames.back().time;
  EXPECT_DOUBLE_EQ(trace["time_range"][0].get<double>(), t0);
  EXPECT_DOUBLE_EQ(trace["time_range"][1].get<double>(), t1);
  const auto columnOf = [&](double time) {
    return plot[0] + (time - t0) / (t1 - t0) * (plot[2] - plot[0]);
  };
  double previous = -1.0;
  for (const std::size_t k : {5u, 20u}) {
    const Image frame = readPng((out / index["frames"][k]["file"].get<std::string>()).string());
    const double cursor = testing::cursorColumn(frame, 0, 0, plot, false);
    EXPECT_NEAR(cursor, columnOf(t.frames[k].time), 1.0) << k;
    EXPECT_GT(cursor, previous) << k;  // later: further right
    previous = cursor;
    if (k != 20u) continue;
    // The curve (dark ink) crosses a column at the row of the displacement there.
    for (const double share : {0.1, 0.35, 0.85}) {
      const double time = t0 + share * (t1 - t0);
      const int x = static_cast<int>(std::lround(columnOf(time)));
      double rows = 0.0;
      int dark = 0;
      for (int y = static_cast<int>(plot[1]); y <= static_cast<int>(plot[3]); ++y) {
        const std::uint8_t* p = frame.pixel(x, y);
        if (p[0] < 90 && p[1] < 90 && p[2] < 90) {
          rows += y;
          ++dark;
        }
      }
      ASSERT_GT(dark, 0) << share;
      const double expected =
          plot[1] + 0.5 * (plot[3] - plot[1]) *
                        (1.0 - handDisplacement(time) / trace["amplitude"].get<double>());
      EXPECT_NEAR(rows / dark, expected, 1.5) << share;
    }
  }
  writeSeries(0.25 / kHandFrequency);  // a quarter period off: not this run's
  renderTrajectory(dir_.string(), out.string(), settings);
  const nlohmann::json again = nlohmann::json::parse(fileText(out / "frames.json"))["trace"];
  EXPECT_EQ(again["source"], "trajectory.json");
  EXPECT_EQ(again["samples"].get<int>(), 32);
}

// Colour by speed and by contact, end to end from a trajectory: a sphere at rest on the floor
// (left) and one flying at 1 m/s (right, above the speed bar's 0.5 m/s top). By speed the
// left one wears the map's bottom (dark violet) and the right one its top (yellow); by
// contact the left one the floor's orange and the right one the free blue. A pixel is a
// colour's when its direction in RGB is within 8 degrees of the colour's (lighting scales
// all channels alike).
TEST_F(Render, SpeedAndContactColoursFollowTheirMaps) {
  Scene scene = testing::isolatedScene(2);
  scene.cavity = CavityGeometry{0.058, 0.038, 0.038, testing::acrylic()};
  scene.time.step = 2e-6;
  const World world = testing::worldWith(scene, {Vec3(0.015, 0.003, 0.019), Vec3(0.043, 0.019, 0.019)},
                                         {Vec3::Zero(), Vec3(0.6, 0.8, 0.0)});
  TrajectoryWriter writer(dir_.string(), scene);
  writer.append(world);
  writer.finish();
  const auto share = [](const Image& image, int from, int to, const std::array<float, 3>& c) {
    const float norm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    int n = 0;
    for (int r = 0; r < image.height; ++r) {
      for (int col = from; col < to; ++col) {
        const std::uint8_t* p = image.pixel(col, r);
        const float length = std::sqrt(float(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
        const float dot = (float(p[0]) * c[0] + float(p[1]) * c[1] + float(p[2]) * c[2]) /
                          (length * norm + 1e-6f);
        n += dot > std::cos(8.0f * float(M_PI) / 180.0f);
      }
    }
    return n;
  };
  const auto expectColours = [&](ColourChoice colour, const std::array<float, 3>& left,
                                 const std::array<float, 3>& right, const char* what) {
    SCOPED_TRACE(what);
    RenderSettings settings;
    settings.width = 320;
    settings.height = 180;
    settings.view = ViewChoice::Side;
    settings.colour = colour;
    settings.speedMax = 0.5;
    settings.contactSheet = false;
    const fs::path out = dir_ / what;
    renderTrajectory(dir_.string(), out.string(), settings);
    const Image image = readPng((out / "frame_0000.png").string());
    // The cavity fills the left 84% of the frame (the colour bar is right of it).
    const int middle = static_cast<int>(0.42 * 320), end = static_cast<int>(0.84 * 320);
    EXPECT_GT(share(image, 0, middle, left), 100);
    EXPECT_GT(share(image, middle, end, right), 100);
    EXPECT_EQ(share(image, 0, middle, right), 0);
    EXPECT_EQ(share(image, middle, end, left), 0);
  };
  expectColours(ColourChoice::Speed, colourMap(0.0f), colourMap(1.0f), "speed");
  expectColours(ColourChoice::Contact, {0.95f, 0.55f, 0.15f}, {0.25f, 0.45f, 0.80f}, "contact");
  // The map itself: viridis's ends, and brighter all the way up.
  EXPECT_NEAR(colourMap(0.0f)[0], 0.267f, 1e-6f);
  EXPECT_NEAR(colourMap(1.0f)[1], 0.906f, 1e-6f);
  EXPECT_EQ(colourMap(-1.0f), colourMap(0.0f));
  EXPECT_EQ(colourMap(2.0f), colourMap(1.0f));
  float previous = -1.0f;
  for (int k = 0; k <= 100; ++k) {
    const auto c = colourMap(static_cast<float>(k) / 100.0f);
    const float luminance = 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
    EXPECT_GT(luminance, previous) << k;
    previous = luminance;
  }
}

TEST_F(Render, MissingOrOlderTrajectoriesAreRefusedWithAReason) {
  try {
    readTrajectory(dir_.string());
    FAIL() << "no trajectory: must throw";
  } catch (const TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("no trajectory here"), std::string::npos) << e.what();
  }
  std::ofstream(dir_ / "trajectory.json") << R"({"format": "granudamp-trajectory", "version": 0})";
  try {
    readTrajectory(dir_.string());
    FAIL() << "older version: must throw";
  } catch (const TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory format version 0 is not supported"),
              std::string::npos) << e.what();
  }
}

// The one table of view and colour names that the case schema and the CLI both read.
TEST(ChoiceNames, EachNameNamesItsChoiceInTheDocumentedOrder) {
  EXPECT_EQ(choiceNames(kViews), (std::vector<std::string>{"perspective", "side", "top"}));
  EXPECT_EQ(choiceNames(kColours), (std::vector<std::string>{"speed", "contact", "single"}));
  for (const auto& c : kViews) EXPECT_EQ(valueNamed(kViews, c.name), c.value);
  for (const auto& c : kColours) EXPECT_EQ(valueNamed(kColours, c.name), c.value);
  EXPECT_EQ(kViews[0].value, RenderSettings{}.view);  // the first name is the default
  EXPECT_EQ(kColours[0].value, RenderSettings{}.colour);
}

}  // namespace
}  // namespace granudamp

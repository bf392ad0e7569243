#include "trajectory_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>

#include "frame_renderer.hpp"
#include "offscreen_context.hpp"
#include "file_io.hpp"
#include "trajectory_file.hpp"

namespace granudamp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

float relativeSpeed(const float* record, double cavityV) {
  const double vx = record[7] - cavityV;
  return static_cast<float>(std::sqrt(vx * vx + record[8] * record[8] + record[9] * record[9]));
}

std::string numbered(const char* stem, std::size_t k, const char* extension) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04zu.%s", stem, k, extension);
  return name;
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Colours of frame k, and the speed scale for the colour bar.
void colourFrame(const Trajectory& t, std::size_t k, const RenderSettings& settings,
                 float speedScale, std::vector<float>& colours) {
  const float* records = t.frameRecords(k);
  colours.resize(static_cast<std::size_t>(t.particleCount) * 3);
  for (int i = 0; i < t.particleCount; ++i) {
    const float* r = records + static_cast<std::size_t>(i) * kFloatsPerParticle;
    std::array<float, 3> c{0.35f, 0.55f, 0.85f};
    if (settings.colour == ColourChoice::Speed) {
      c = colourMap(relativeSpeed(r, t.frames[k].cavityV) / speedScale);
    } else if (settings.colour == ColourChoice::Contact) {
      c = r[1] < kOnFloorReach * t.radii[static_cast<std::size_t>(i)]
              ? std::array<float, 3>{0.95f, 0.55f, 0.15f}
                                                      : std::array<float, 3>{0.25f, 0.45f, 0.80f};
    }
    std::copy(c.begin(), c.end(), &colours[static_cast<std::size_t>(i) * 3]);
  }
}

FrameScene sceneOf(const Trajectory& t, std::size_t k, const std::vector<float>& positions,
                   const std::vector<float>& orientations, const std::vector<float>& colours,
                   const RenderSettings& settings, float speedScale, double motionMin,
                   double motionMax) {
  FrameScene s;
  s.count = t.particleCount;
  s.positions = positions.data();
  s.orientations = settings.marks ? orientations.data() : nullptr;
  s.radii = t.radii.data();
  s.colours = colours.data();
  s.cavityX = t.frames[k].cavityX;
  s.length = t.length;
  s.height = t.height;
  s.width = t.width;
  s.motionMin = motionMin;
  s.motionMax = motionMax;
  const TrajectoryFrame& f = t.frames[k];
  s.lines = {format("t = %.4f s", f.time) + format("   phase %.0f deg", f.phase),
             format("x = %+.2f mm", 1e3 * f.cavityX) +
                 format("   %.0f on the floor", static_cast<double>(f.floorContacts))};
  if (settings.colour == ColourChoice::Speed) {
    s.colourBar = ColourBar{true, 0.0f, speedScale, "speed rel. to cavity (m/s)"};
  } else if (settings.colour == ColourChoice::Contact) {
    s.lines.push_back("orange: on the floor, blue: not");
  }
  return s;
}

void splitRecords(const Trajectory& t, std::size_t k, std::vector<float>& positions,
                  std::vector<float>& orientations) {
  const float* records = t.frameRecords(k);
  const std::size_t n = static_cast<std::size_t>(t.particleCount);
  positions.resize(3 * n);
  orientations.resize(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* r = records + i * kFloatsPerParticle;
    std::copy(r, r + 3, &positions[3 * i]);
    std::copy(r + 3, r + 7, &orientations[4 * i]);
  }
}

void writeVtkFrame(const std::string& path, const Trajectory& t, std::size_t k) {
  std::ofstream out(path);
  const float* records = t.frameRecords(k);
  const int n = t.particleCount;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      << "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n"
      << "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  const auto field = [&](int first, int components) {
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < components; ++c) {
        out << records[static_cast<std::size_t>(i) * kFloatsPerParticle + first + c] << ' ';
      }
      out << '\n';
    }
  };
  field(0, 3);
  out << "</DataArray>\n</Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
      << "<DataArray type=\"Float32\" Name=\"radius\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) out << t.radii[static_cast<std::size_t>(i)] << '\n';
  out << "</DataArray>\n<DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" "
      << "format=\"ascii\">\n";
  field(7, 3);
  out << "</DataArray>\n<DataArray type=\"Float32\" Name=\"orientation\" "
      << "NumberOfComponents=\"4\" format=\"ascii\">\n";
  field(3, 4);
  out << "</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw RenderError(path + ": write failed");
}

// The cavity at frame k as a closed box of six quads, displaced by the cavity's x.
void writeVtkCavity(const std::string& path, const Trajectory& t, std::size_t k) {
  std::ofstream out(path);
  const double x0 = t.frames[k].cavityX, L = t.length, H = t.height, W = t.width;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"8\" NumberOfPolys=\"6\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  const double corners[8][3] = {{0, 0, 0}, {L, 0, 0}, {L, H, 0}, {0, H, 0},
                                {0, 0, W}, {L, 0, W}, {L, H, W}, {0, H, W}};
  for (const auto& c : corners) out << x0 + c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  out << "</DataArray>\n</Points>\n<Polys>\n"
      << "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n"
      << "0 1 5 4\n3 7 6 2\n0 3 2 1\n4 5 6 7\n0 4 7 3\n1 2 6 5\n</DataArray>\n"
      << "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4 8 12 16 20 24</DataArray>\n"
      << "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw RenderError(path + ": write failed");
}

}  // namespace

RenderSummary renderTrajectory(const std::string& runDir, const std::string& outDir,
                               const RenderSettings& settings) {
  const Trajectory t = readTrajectory(runDir);
  std::error_code error;
  fs::create_directories(outDir, error);
  if (error) throw RenderError(outDir + ": cannot create: " + error.message());
  // Frames of an earlier rendering into the same folder would mix with these.
  for (const auto& entry : fs::directory_iterator(outDir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") fs::remove(entry.path());
  }

  // Speed scale: the 98th percentile over the whole sequence, unless given.
  float speedScale = static_cast<float>(settings.speedMax);
  if (speedScale <= 0.0f) {
    std::vector<float> speeds;
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
      for (int i = 0; i < t.particleCount; ++i) {
        speeds.push_back(relativeSpeed(
            t.frameRecords(k) + static_cast<std::size_t>(i) * kFloatsPerParticle, t.frames[k].cavityV));
      }
    }
    if (!speeds.empty()) {
      const std::size_t at = static_cast<std::size_t>(0.98 * static_cast<double>(speeds.size() - 1));
      std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(at), speeds.end());
      speedScale = speeds[at];
    }
    speedScale = std::max(speedScale, 1e-3f);
  }
  double motionMin = 0.0, motionMax = 0.0;
  for (const TrajectoryFrame& f : t.frames) {
    motionMin = std::min(motionMin, f.cavityX);
    motionMax = std::max(motionMax, f.cavityX);
  }

  const auto context = OffscreenContext::create();
  RenderSummary summary;
  std::vector<float> positions, orientations, colours;
  json frames = json::array();
  {
    // Frame k is encoded on a second thread while frame k + 1 is drawn.
    FrameRenderer renderer(settings.width, settings.height, settings.view);
    std::future<double> encoding;
    const Clock::time_point start = Clock::now();
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
      const Clock::time_point mark = Clock::now();
      splitRecords(t, k, positions, orientations);
      colourFrame(t, k, settings, speedScale, colours);
      Image image = renderer.render(sceneOf(t, k, positions, orientations, colours, settings,
                                            speedScale, motionMin, motionMax));
      summary.renderSeconds += std::chrono::duration<double>(Clock::now() - mark).count();
      if (encoding.valid()) summary.encodeSeconds += encoding.get();
      const std::string name = numbered("frame", k, "png");
      encoding = std::async(std::launch::async,
                            [path = (fs::path(outDir) / name).string(), frame = std::move(image)] {
                              const Clock::time_point begin = Clock::now();
                              writePng(path, frame);
                              return std::chrono::duration<double>(Clock::now() - begin).count();
                            });
      const TrajectoryFrame& f = t.frames[k];
      frames.push_back({{"file", name}, {"time", f.time}, {"phase_degrees", f.phase},
                        {"cavity_x", f.cavityX}, {"floor_contacts", f.floorContacts},
                        {"floor_overlaps", f.floorOverlaps}});
    }
    if (encoding.valid()) summary.encodeSeconds += encoding.get();
    summary.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    summary.frames = static_cast<int>(t.frames.size());
  }

  if (settings.contactSheet) {
    // Eight tiles at phases 0, 45, ..., 315 degrees, from the last recorded period (or the
    // whole recording when it is shorter), two rows.
    const double period = 1.0 / t.frequency;
    const double lastPeriodStart = t.frames.back().time - period * (1.0 - 1e-9);
    const int columns = 4, rows = 2;
    const int tileW = std::max(16, settings.width / 2), tileH = std::max(16, settings.height / 2);
    Image sheet;
    sheet.width = columns * tileW;
    sheet.height = rows * tileH;
    sheet.rgba.assign(4 * static_cast<std::size_t>(sheet.width) * sheet.height, 255);
    FrameRenderer tiles(tileW, tileH, settings.view);
    const auto phaseDistance = [](double a, double b) {
      const double d = std::fmod(std::abs(a - b), 360.0);
      return std::min(d, 360.0 - d);
    };
    for (int tile = 0; tile < columns * rows; ++tile) {
      const double wanted = 360.0 * tile / (columns * rows);
      std::size_t best = t.frames.size() - 1;
      for (std::size_t k = 0; k < t.frames.size(); ++k) {
        if (t.frames[k].time < lastPeriodStart && t.frames.front().time < lastPeriodStart) continue;
        if (phaseDistance(t.frames[k].phase, wanted) < phaseDistance(t.frames[best].phase, wanted)) {
          best = k;
        }
      }
      splitRecords(t, best, positions, orientations);
      colourFrame(t, best, settings, speedScale, colours);
      const Image image = tiles.render(sceneOf(t, best, positions, orientations, colours, settings,
                                               speedScale, motionMin, motionMax));
      const int x0 = (tile % columns) * tileW, y0 = (tile / columns) * tileH;
      for (int y = 0; y < tileH; ++y) {
        std::copy_n(image.pixel(0, y), 4 * static_cast<std::size_t>(tileW), sheet.pixel(x0, y0 + y));
      }
    }
    summary.contactSheet = (fs::path(outDir) / "contact_sheet.png").string();
    writePng(summary.contactSheet, sheet);
  }

  if (settings.vtk) {
    const fs::path vtkDir = fs::path(outDir) / "vtk";
    fs::create_directories(vtkDir);
    std::string collection = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
      const std::string name = numbered("particles", k, "vtp");
      const std::string cavity = numbered("cavity", k, "vtp");
      writeVtkFrame((vtkDir / name).string(), t, k);
      writeVtkCavity((vtkDir / cavity).string(), t, k);
      const std::string time = format("%.9g", t.frames[k].time);
      collection += "<DataSet timestep=\"" + time + "\" part=\"0\" file=\"" + name + "\"/>\n";
      collection += "<DataSet timestep=\"" + time + "\" part=\"1\" file=\"" + cavity + "\"/>\n";
    }
    collection += "</Collection>\n</VTKFile>\n";
    writeFileAtomically((vtkDir / "trajectory.pvd").string(), collection);
  }

  const json index = {{"frames", frames},
                      {"speed_scale", speedScale},
                      {"width", settings.width},
                      {"height", settings.height},
                      {"render_seconds", summary.renderSeconds},
                      {"encode_seconds", summary.encodeSeconds},
                      {"frames_wall_seconds", summary.wallSeconds},
                      {"renderer", context->description()}};
  writeFileAtomically((fs::path(outDir) / "frames.json").string(), index.dump(1) + "\n");
  return summary;
}

}  // namespace granudamp

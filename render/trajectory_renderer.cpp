#include "trajectory_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "case_schema.hpp"
#include "cavity_trace.hpp"
#include "contact_sheet.hpp"
#include "frame_renderer.hpp"
#include "offscreen_context.hpp"
#include "file_io.hpp"
#include "trajectory_file.hpp"

namespace granudamp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

// The particle's speed relative to the cavity, which moves at cavityV along driveAxis.
float relativeSpeed(const float* record, double cavityV, int driveAxis) {
  Eigen::Vector3d v(record[7], record[8], record[9]);
  v[driveAxis] -= cavityV;
  return static_cast<float>(v.norm());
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
      c = colourMap(relativeSpeed(r, t.frames[k].cavityVelocity, t.driveAxis()) / speedScale);
    } else if (settings.colour == ColourChoice::Contact) {
      c = r[1] - t.floorHeight(k) < kOnFloorReach * t.radii[static_cast<std::size_t>(i)]
              ? std::array<float, 3>{0.95f, 0.55f, 0.15f}
                                                      : std::array<float, 3>{0.25f, 0.45f, 0.80f};
    }
    std::copy(c.begin(), c.end(), &colours[static_cast<std::size_t>(i) * 3]);
  }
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

// The cavity at frame k as a closed box of six quads, displaced along the drive's axis.
void writeVtkCavity(const std::string& path, const Trajectory& t, std::size_t k) {
  std::ofstream out(path);
  const double L = t.length, H = t.height, W = t.width;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  offset[t.driveAxis()] = t.frames[k].cavityDisplacement;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"8\" NumberOfPolys=\"6\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  const double corners[8][3] = {{0, 0, 0}, {L, 0, 0}, {L, H, 0}, {0, H, 0},
                                {0, 0, W}, {L, 0, W}, {L, H, W}, {0, H, W}};
  for (const auto& c : corners) {
    out << offset.x() + c[0] << ' ' << offset.y() + c[1] << ' ' << offset.z() + c[2] << '\n';
  }
  out << "</DataArray>\n</Points>\n<Polys>\n"
      << "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n"
      << "0 1 5 4\n3 7 6 2\n0 3 2 1\n4 5 6 7\n0 4 7 3\n1 2 6 5\n</DataArray>\n"
      << "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4 8 12 16 20 24</DataArray>\n"
      << "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out) throw RenderError(path + ": write failed");
}

// The scenes of one trajectory's frames: the colour scale and framing fixed over the whole
// sequence, the per-frame arrays reused from frame to frame.
class FramePainter {
 public:
  FramePainter(const Trajectory& t, const RenderSettings& settings, float speedScale,
               const CavityTrace& trace)
      : t_(t), settings_(settings), speedScale_(speedScale), trace_(trace) {
    for (const TrajectoryFrame& f : t.frames) {
      motionMin_ = std::min(motionMin_, f.cavityDisplacement);
      motionMax_ = std::max(motionMax_, f.cavityDisplacement);
    }
  }

  // Frame k's scene; its arrays hold until the next call.
  const FrameScene& scene(std::size_t k) {
    splitRecords(t_, k, positions_, orientations_);
    colourFrame(t_, k, settings_, speedScale_, colours_);
    scene_ = sceneOf(k);
    return scene_;
  }

 private:
  FrameScene sceneOf(std::size_t k) const {
    FrameScene s;
    s.count = t_.particleCount;
    s.positions = positions_.data();
    s.orientations = settings_.marks ? orientations_.data() : nullptr;
    s.radii = t_.radii.data();
    s.colours = colours_.data();
    s.cavityDisplacement = t_.frames[k].cavityDisplacement;
    s.driveAxis = t_.driveAxis();
    s.length = t_.length;
    s.height = t_.height;
    s.width = t_.width;
    s.motionMin = motionMin_;
    s.motionMax = motionMax_;
    const TrajectoryFrame& f = t_.frames[k];
    s.lines = {format("t = %.4f s", f.time) + format("   phase %.0f deg", f.phase),
               (t_.driveAxis() == 1 ? "y = " : "x = ") + signedMillimetres(f.cavityDisplacement) +
                   format("   %.0f on the floor", static_cast<double>(f.floorContacts))};
    if (settings_.colour == ColourChoice::Speed) {
      s.colourBar = ColourBar{true, 0.0f, speedScale_, "speed rel. to cavity (m/s)"};
    } else if (settings_.colour == ColourChoice::Contact) {
      s.lines.push_back("orange: on the floor, blue: not");
    }
    s.trace = &trace_;
    s.time = f.time;
    return s;
  }

  const Trajectory& t_;
  const RenderSettings& settings_;
  float speedScale_;
  const CavityTrace& trace_;
  double motionMin_ = 0.0, motionMax_ = 0.0;  // m, range of the displacement over the sequence
  std::vector<float> positions_, orientations_, colours_;
  FrameScene scene_;
};

// Creates outDir and removes the frames and video of an earlier rendering there, which would
// mix with these.
void prepareFrameFolder(const std::string& outDir) {
  std::error_code error;
  fs::create_directories(outDir, error);
  if (error) throw RenderError(outDir + ": cannot create: " + error.message());
  for (const auto& entry : fs::directory_iterator(outDir)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png";
    const bool unfinished = entry.path().extension() == ".part";  // of a killed rendering
    if (frame || unfinished || name == "flow.mp4" || name == "flow.webp") fs::remove(entry.path());
  }
}

// The top of the speed colour bar: the 98th percentile over the whole sequence, unless given.
float speedScaleOf(const Trajectory& t, const RenderSettings& settings) {
  float speedScale = static_cast<float>(settings.speedMax);
  if (speedScale > 0.0f) return speedScale;
  std::vector<float> speeds;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    for (int i = 0; i < t.particleCount; ++i) {
      speeds.push_back(relativeSpeed(
          t.frameRecords(k) + static_cast<std::size_t>(i) * kFloatsPerParticle,
          t.frames[k].cavityVelocity, t.driveAxis()));
    }
  }
  if (!speeds.empty()) {
    const std::size_t at = static_cast<std::size_t>(0.98 * static_cast<double>(speeds.size() - 1));
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(at), speeds.end());
    speedScale = speeds[at];
  }
  return std::max(speedScale, 1e-3f);
}

// Every frame as outDir/frame_NNNN.png, timed into `summary`; returns the frames' index entries.
// Frame k is encoded on a second thread while frame k + 1 is drawn.
json writeFrames(const Trajectory& t, const RenderSettings& settings, FramePainter& painter,
                 const std::string& outDir, VideoEncoder* video, RenderSummary& summary) {
  json frames = json::array();
  FrameRenderer renderer(settings.width, settings.height, settings.view);
  std::future<double> encoding;
  const Clock::time_point start = Clock::now();
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const Clock::time_point mark = Clock::now();
    Image image = renderer.render(painter.scene(k));
    summary.renderSeconds += std::chrono::duration<double>(Clock::now() - mark).count();
    if (encoding.valid()) summary.encodeSeconds += encoding.get();
    const std::string name = numbered("frame", k, "png");
    encoding = std::async(std::launch::async, [path = (fs::path(outDir) / name).string(),
                                               frame = std::move(image), video] {
      const Clock::time_point begin = Clock::now();
      writePng(path, frame);
      if (video) video->add(frame);  // piped to ffmpeg in frame order: one encode at a time
      return std::chrono::duration<double>(Clock::now() - begin).count();
    });
    const TrajectoryFrame& f = t.frames[k];
    frames.push_back({{"file", name}, {"time", f.time}, {"phase_degrees", f.phase},
                      {"cavity_displacement", f.cavityDisplacement},
                      {"floor_contacts", f.floorContacts},
                      {"floor_overlaps", f.floorOverlaps}});
  }
  if (encoding.valid()) summary.encodeSeconds += encoding.get();
  summary.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.frames = static_cast<int>(t.frames.size());
  return frames;
}

json rectangle(const PixelRect& r) { return json::array({r.x0, r.y0, r.x1, r.y1}); }

// outDir/contact_sheet.png (contact_sheet.hpp); returns its entry in frames.json: the tiles'
// frames and where the sheet put them.
json writeContactSheet(const Trajectory& t, const RenderSettings& settings, FramePainter& painter,
                       const CavityTrace& trace, float speedScale, const std::string& outDir) {
  const ContactSheetLayout layout = contactSheetLayout(
      contactSheetFrames(t), tileAspect(painter.scene(0), settings.view), t.driveAxis(), settings);
  FrameRenderer canvas(layout.width, layout.height, settings.view, layout.text);
  canvas.clear();
  json tiles = json::array();
  for (const ContactSheetTile& tile : layout.tiles) {
    const FrameScene& s = painter.scene(tile.frame);
    canvas.drawScene(s,
                     tileCamera(s, settings.view, static_cast<int>(tile.scene.width()),
                                static_cast<int>(tile.scene.height())),
                     tile.scene);
    const TrajectoryFrame& f = t.frames[tile.frame];
    tiles.push_back({{"frame", tile.frame},
                     {"time", f.time},
                     {"phase_degrees", f.phase},
                     {"cavity_displacement", f.cavityDisplacement},
                     {"scene", rectangle(tile.scene)},
                     {"gauge", rectangle(tile.gauge)}});
  }
  const std::string path = (fs::path(outDir) / "contact_sheet.png").string();
  writePng(path, canvas.finish(contactSheetMarks(layout, t, trace, settings, speedScale)));
  json entry = {{"file", "contact_sheet.png"},
                {"width", layout.width},
                {"height", layout.height},
                {"amplitude", trace.amplitude},
                {"tiles", tiles}};
  if (layout.colourBar.width() > 0.0f) entry["colour_bar"] = rectangle(layout.colourBar);
  return entry;
}

// outDir/vtk: particles and cavity of every frame, and the .pvd series that ties them to times.
void writeVtkSeries(const Trajectory& t, const std::string& outDir) {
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

}  // namespace

RenderSummary renderTrajectory(const std::string& runDir, const std::string& outDir,
                               const RenderSettings& settings) {
  const Trajectory t = readTrajectory(runDir);
  prepareFrameFolder(outDir);
  const float speedScale = speedScaleOf(t, settings);
  const auto context = OffscreenContext::create();
  const CavityTrace trace = cavityTrace(runDir, t);
  FramePainter painter(t, settings, speedScale, trace);
  RenderSummary summary;
  std::optional<VideoEncoder> video;
  if (settings.video) video.emplace(outDir, settings.width, settings.height);
  const json frames = writeFrames(t, settings, painter, outDir, video ? &*video : nullptr, summary);
  std::string videoProblem;
  if (video) {
    try {
      summary.video = video->finish();
    } catch (const RenderError& e) {
      videoProblem = e.what();
    }
  }
  json sheet;
  if (settings.contactSheet) {
    sheet = writeContactSheet(t, settings, painter, trace, speedScale, outDir);
    summary.contactSheet = (fs::path(outDir) / "contact_sheet.png").string();
  }
  if (settings.vtk) writeVtkSeries(t, outDir);
  json index = {{"frames", frames},
                      {"direction", nameOf(kDriveDirections, t.direction)},
                      {"speed_scale", speedScale},
                      {"width", settings.width},
                      {"height", settings.height},
                      {"render_seconds", summary.renderSeconds},
                      {"encode_seconds", summary.encodeSeconds},
                      {"frames_wall_seconds", summary.wallSeconds},
                      {"renderer", context->description()}};
  const FrameLayout layout = frameLayout(settings.width, settings.height, true);
  if (layout.plot.width() > 0.0f) {
    index["trace"] = {{"source", trace.source},
                      {"samples", trace.time.size()},
                      {"amplitude", trace.amplitude},
                      {"time_range", {trace.time.front(), trace.time.back()}},
                      {"plot", rectangle(layout.plot)}};
  }
  if (!sheet.is_null()) index["contact_sheet"] = sheet;
  if (summary.video) {
    index["video"] = {{"file", fs::path(summary.video->video).filename().string()},
                      {"animation", fs::path(summary.video->animation).filename().string()},
                      {"frames_per_second", kVideoFramesPerSecond},
                      {"bytes", summary.video->videoBytes},
                      {"animation_bytes", summary.video->animationBytes},
                      {"encode_seconds", summary.video->encodeSeconds}};
  }
  writeFileAtomically((fs::path(outDir) / "frames.json").string(), index.dump(1) + "\n");
  if (!videoProblem.empty()) throw RenderError(outDir + ": no video: " + videoProblem);
  return summary;
}

}  // namespace granudamp

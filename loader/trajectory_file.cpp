#include "trajectory_file.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "case_schema.hpp"
#include "drive_frame.hpp"
#include "file_io.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json frameJson(const TrajectoryFrame& f) {
  return {{"time", f.time},
          {"phase_degrees", f.phase},
          {"cavity_displacement", f.cavityDisplacement},
          {"cavity_velocity", f.cavityVelocity},
          {"floor_contacts", f.floorContacts},
          {"floor_overlaps", f.floorOverlaps}};
}

json framesJson(const std::vector<TrajectoryFrame>& frames) {
  json out = json::array();
  for (const TrajectoryFrame& f : frames) out.push_back(frameJson(f));
  return out;
}

// Version 1 named the displacement by the one axis it knew.
TrajectoryFrame frameOf(const json& f, int version) {
  const bool first = version == 1;
  return TrajectoryFrame{f.at("time").get<double>(),
                         f.at("phase_degrees").get<double>(),
                         f.at(first ? "cavity_x" : "cavity_displacement").get<double>(),
                         f.at(first ? "cavity_v" : "cavity_velocity").get<double>(),
                         f.at("floor_contacts").get<int>(),
                         f.at("floor_overlaps").get<int>()};
}

// The value of a name the table holds; a TrajectoryError for any other.
template <class T, std::size_t N>
T namedIn(const NamedChoice<T> (&table)[N], const std::string& name, const std::string& what,
          const fs::path& indexPath) {
  if (const std::optional<T> value = findNamed(table, name)) return *value;
  throw TrajectoryError(indexPath.string() + ": unknown " + what + " '" + name + "'");
}

// The index's description of the sequence, checked, without the records.
Trajectory readIndex(const fs::path& indexPath) {
  std::ifstream in(indexPath);
  if (!in) {
    throw TrajectoryError(indexPath.string() +
                          ": no trajectory here (run a case with output.trajectory.enabled)");
  }
  json index;
  try {
    index = json::parse(in);
  } catch (const json::exception& e) {
    throw TrajectoryError(indexPath.string() + ": not valid JSON: " + e.what());
  }
  Trajectory t;
  try {
    if (!index.is_object() || index.value("format", "") != "granudamp-trajectory") {
      throw TrajectoryError(indexPath.string() + ": not a granudamp trajectory index");
    }
    const json& version = index.at("version");
    const int number = version.is_number_integer() ? version.get<int>() : 0;
    if (number != 1 && number != kTrajectoryVersion) {
      throw TrajectoryError(indexPath.string() + ": trajectory format version " + version.dump() +
                            " is not supported (this granudamp reads versions 1 and " +
                            std::to_string(kTrajectoryVersion) + "); rerun the case to record it again");
    }
    t.particleCount = index.at("particle_count").get<int>();
    for (const json& r : index.at("radii")) t.radii.push_back(r.get<float>());
    t.length = index.at("cavity").at("length").get<double>();
    t.height = index.at("cavity").at("height").get<double>();
    t.width = index.at("cavity").at("width").get<double>();
    const json& excitation = index.at("excitation");
    t.mode = namedIn(kExcitationModes, excitation.at("mode").get<std::string>(),
                     "excitation mode", indexPath);
    t.direction = namedIn(kDriveDirections, excitation.value("direction", "horizontal"),
                          "excitation direction", indexPath);
    t.amplitude = excitation.at("amplitude").get<double>();
    t.frequency = excitation.at("frequency").get<double>();
    for (const json& f : index.at("frames")) t.frames.push_back(frameOf(f, number));
  } catch (const json::exception& e) {
    throw TrajectoryError(indexPath.string() + ": malformed index: " + e.what());
  }
  if (static_cast<int>(t.radii.size()) != t.particleCount) {
    throw TrajectoryError(indexPath.string() + ": radii and particle_count disagree");
  }
  if (t.frames.empty()) throw TrajectoryError(indexPath.string() + ": holds no frames");
  return t;
}

}  // namespace

int countNearFloor(const float* records, const std::vector<float>& radii, float reach,
                   double floorY) {
  int near = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    near += records[i * kFloatsPerParticle + 1] - floorY < reach * radii[i];  // y of the centre
  }
  return near;
}

TrajectoryWriter::TrajectoryWriter(const std::string& dir, const Scene& scene)
    : dir_(dir), scene_(scene) {
  std::error_code ignored;
  fs::remove(fs::path(dir) / "trajectory.json", ignored);
  const std::string path = (fs::path(dir) / "trajectory.bin").string();
  binary_.open(path, std::ios::binary | std::ios::trunc);
  if (!binary_) throw std::runtime_error(path + ": cannot open for writing");
}

TrajectoryWriter::TrajectoryWriter(const std::string& dir, const Scene& scene,
                                   const json& position)
    : dir_(dir), scene_(scene) {
  const fs::path path = fs::path(dir) / "trajectory.bin";
  const auto bytes = position.at("bytes").get<std::uintmax_t>();
  std::error_code error;
  if (fs::file_size(path, error) < bytes || error) {
    throw std::runtime_error(path.string() + ": shorter than its checkpoint says (" +
                             std::to_string(bytes) + " bytes): cannot resume");
  }
  fs::resize_file(path, bytes);
  binary_.open(path, std::ios::binary | std::ios::app);
  if (!binary_) throw std::runtime_error(path.string() + ": cannot open for writing");
  for (const json& f : position.at("frames")) frames_.push_back(frameOf(f, kTrajectoryVersion));
  radii_ = position.at("radii").get<std::vector<float>>();
}

json TrajectoryWriter::position() {
  binary_.flush();
  if (!binary_) throw std::runtime_error(dir_ + "/trajectory.bin: write failed");
  return {{"bytes", static_cast<std::uintmax_t>(binary_.tellp())},
          {"frames", framesJson(frames_)},
          {"radii", radii_}};
}

void TrajectoryWriter::append(const World& world) {
  const ParticleStore& p = world.particles();
  const int n = p.size();
  buffer_.resize(static_cast<std::size_t>(n) * kFloatsPerParticle);
  const DriveFrame frame(scene_.excitation.direction, scene_.cavity.length);
  // In placement order: the engine may renumber particles (cell order), the file does not.
  for (int i = 0; i < n; ++i) {
    float* r = &buffer_[static_cast<std::size_t>(p.id[i]) * kFloatsPerParticle];
    const Vec3 position = frame.position(p.position.col(i));
    const Eigen::Quaterniond q = frame.orientation(Eigen::Quaterniond(
        p.orientation(0, i), p.orientation(1, i), p.orientation(2, i), p.orientation(3, i)));
    const Vec3 velocity = frame.vector(p.velocity.col(i));
    const double values[kFloatsPerParticle] = {position.x(), position.y(), position.z(),
                                               q.w(),        q.x(),        q.y(),
                                               q.z(),        velocity.x(), velocity.y(),
                                               velocity.z()};
    for (int a = 0; a < kFloatsPerParticle; ++a) r[a] = static_cast<float>(values[a]);
  }
  binary_.write(reinterpret_cast<const char*>(buffer_.data()),
                static_cast<std::streamsize>(buffer_.size() * sizeof(float)));
  if (!binary_) throw std::runtime_error(dir_ + "/trajectory.bin: write failed");
  if (radii_.empty()) {
    radii_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) radii_[p.id[i]] = static_cast<float>(p.radius[i]);
  }
  TrajectoryFrame f;
  f.time = world.driveTime();
  const double turns = scene_.excitation.frequency * f.time;
  f.phase = 360.0 * (turns - std::floor(turns));
  f.cavityDisplacement = world.cavityPosition();
  f.cavityVelocity = world.cavityVelocity();
  const double floorY = frame.vertical() ? f.cavityDisplacement : 0.0;
  f.floorContacts = countNearFloor(buffer_.data(), radii_, kOnFloorReach, floorY);
  f.floorOverlaps = countNearFloor(buffer_.data(), radii_, 1.0f, floorY);
  frames_.push_back(f);
}

void TrajectoryWriter::finish() {
  binary_.close();
  if (!binary_) throw std::runtime_error(dir_ + "/trajectory.bin: write failed");
  const json frames = framesJson(frames_);
  json radii = json::array();
  for (const float r : radii_) radii.push_back(r);
  const json index = {
      {"format", "granudamp-trajectory"},
      {"version", kTrajectoryVersion},
      {"binary", "trajectory.bin"},
      {"layout", "per frame, per particle: float32 little-endian x y z (m, lab: x along L, y "
                 "up), qw qx qy qz (body to lab), vx vy vz (m/s)"},
      {"particle_count", radii.size()},
      {"radii", radii},
      {"cavity", {{"length", scene_.cavity.length}, {"height", scene_.cavity.height},
                  {"width", scene_.cavity.width}}},
      {"excitation", {{"mode", nameOf(kExcitationModes, scene_.excitation.mode)},
                      {"direction", nameOf(kDriveDirections, scene_.excitation.direction)},
                      {"amplitude", scene_.excitation.amplitude},
                      {"frequency", scene_.excitation.frequency}}},
      {"frames", frames}};
  writeFileAtomically((fs::path(dir_) / "trajectory.json").string(), index.dump(1) + "\n");
}

Trajectory readTrajectory(const std::string& dir, bool withRecords) {
  Trajectory t = readIndex(fs::path(dir) / "trajectory.json");
  const fs::path binaryPath = fs::path(dir) / "trajectory.bin";
  const std::size_t expected =
      t.frames.size() * static_cast<std::size_t>(t.particleCount) * kFloatsPerParticle;
  std::error_code error;
  const std::uintmax_t size = fs::file_size(binaryPath, error);
  if (error) throw TrajectoryError(binaryPath.string() + ": missing");
  if (size != expected * sizeof(float)) {
    throw TrajectoryError(binaryPath.string() + ": " + std::to_string(size) +
                          " bytes, but the index describes " + std::to_string(t.frames.size()) +
                          " frames of " + std::to_string(t.particleCount) + " particles (" +
                          std::to_string(expected * sizeof(float)) + " bytes)");
  }
  if (!withRecords) return t;
  t.records.resize(expected);
  std::ifstream bin(binaryPath, std::ios::binary);
  bin.read(reinterpret_cast<char*>(t.records.data()),
           static_cast<std::streamsize>(expected * sizeof(float)));
  if (!bin) throw TrajectoryError(binaryPath.string() + ": read failed");
  return t;
}

}  // namespace granudamp

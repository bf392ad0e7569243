#include "trajectory_file.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "result_json.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

int countNearFloor(const float* records, const std::vector<float>& radii, float reach) {
  int near = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    near += records[i * kFloatsPerParticle + 1] < reach * radii[i];  // y of the centre
  }
  return near;
}

TrajectoryWriter::TrajectoryWriter(const std::string& dir, const Scene& scene)
    : dir_(dir), scene_(scene) {
  const std::string path = (fs::path(dir) / "trajectory.bin").string();
  binary_.open(path, std::ios::binary | std::ios::trunc);
  if (!binary_) throw TrajectoryError(path + ": cannot open for writing");
}

void TrajectoryWriter::append(const World& world) {
  const ParticleStore& p = world.particles();
  const int n = p.size();
  buffer_.resize(static_cast<std::size_t>(n) * kFloatsPerParticle);
  for (int i = 0; i < n; ++i) {
    float* r = &buffer_[static_cast<std::size_t>(i) * kFloatsPerParticle];
    for (int a = 0; a < 3; ++a) r[a] = static_cast<float>(p.position(a, i));
    for (int a = 0; a < 4; ++a) r[3 + a] = static_cast<float>(p.orientation(a, i));
    for (int a = 0; a < 3; ++a) r[7 + a] = static_cast<float>(p.velocity(a, i));
  }
  binary_.write(reinterpret_cast<const char*>(buffer_.data()),
                static_cast<std::streamsize>(buffer_.size() * sizeof(float)));
  if (!binary_) throw TrajectoryError(dir_ + "/trajectory.bin: write failed");
  TrajectoryFrame f;
  f.time = world.driveTime();
  const double turns = scene_.excitation.frequency * f.time;
  f.phase = 360.0 * (turns - std::floor(turns));
  f.cavityX = world.cavityPosition();
  f.cavityV = world.cavityVelocity();
  std::vector<float> radii(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) radii[static_cast<std::size_t>(i)] = static_cast<float>(p.radius[i]);
  f.floorContacts = countNearFloor(buffer_.data(), radii, kOnFloorReach);
  f.floorOverlaps = countNearFloor(buffer_.data(), radii, 1.0f);
  frames_.push_back(f);
}

void TrajectoryWriter::finish() {
  binary_.close();
  if (!binary_) throw TrajectoryError(dir_ + "/trajectory.bin: write failed");
  json frames = json::array();
  for (const TrajectoryFrame& f : frames_) {
    frames.push_back({{"time", f.time},
                      {"phase_degrees", f.phase},
                      {"cavity_x", f.cavityX},
                      {"cavity_v", f.cavityV},
                      {"floor_contacts", f.floorContacts},
                      {"floor_overlaps", f.floorOverlaps}});
  }
  json radii = json::array();
  for (const Species& s : scene_.species) {
    for (int k = 0; k < s.count; ++k) radii.push_back(s.radius);
  }
  const json index = {
      {"format", "granudamp-trajectory"},
      {"version", kTrajectoryVersion},
      {"binary", "trajectory.bin"},
      {"layout", "per frame, per particle: float32 little-endian x y z (m, lab), qw qx qy qz "
                 "(body to lab), vx vy vz (m/s)"},
      {"particle_count", radii.size()},
      {"radii", radii},
      {"cavity", {{"length", scene_.cavity.length}, {"height", scene_.cavity.height},
                  {"width", scene_.cavity.width}}},
      {"excitation", {{"mode", scene_.excitation.mode == ExcitationMode::Base ? "base" : "prescribed"},
                      {"amplitude", scene_.excitation.amplitude},
                      {"frequency", scene_.excitation.frequency}}},
      {"frames", frames}};
  writeFileAtomically((fs::path(dir_) / "trajectory.json").string(), index.dump(1) + "\n");
}

Trajectory readTrajectory(const std::string& dir, bool withRecords) {
  const fs::path indexPath = fs::path(dir) / "trajectory.json";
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
  if (index.value("format", "") != "granudamp-trajectory") {
    throw TrajectoryError(indexPath.string() + ": not a granudamp trajectory index");
  }
  const int version = index.value("version", 0);
  if (version != kTrajectoryVersion) {
    throw TrajectoryError(indexPath.string() + ": trajectory format version " +
                          std::to_string(version) + " is not supported (this granudamp reads " +
                          "version " + std::to_string(kTrajectoryVersion) +
                          "); rerun the case to record it again");
  }
  Trajectory t;
  try {
    t.particleCount = index.at("particle_count").get<int>();
    for (const json& r : index.at("radii")) t.radii.push_back(r.get<float>());
    t.length = index.at("cavity").at("length").get<double>();
    t.height = index.at("cavity").at("height").get<double>();
    t.width = index.at("cavity").at("width").get<double>();
    t.mode = index.at("excitation").at("mode") == "base" ? ExcitationMode::Base
                                                         : ExcitationMode::Prescribed;
    t.amplitude = index.at("excitation").at("amplitude").get<double>();
    t.frequency = index.at("excitation").at("frequency").get<double>();
    for (const json& f : index.at("frames")) {
      t.frames.push_back(TrajectoryFrame{f.at("time").get<double>(), f.at("phase_degrees").get<double>(),
                                         f.at("cavity_x").get<double>(), f.at("cavity_v").get<double>(),
                                         f.at("floor_contacts").get<int>(),
                                         f.at("floor_overlaps").get<int>()});
    }
  } catch (const json::exception& e) {
    throw TrajectoryError(indexPath.string() + ": malformed index: " + e.what());
  }
  if (static_cast<int>(t.radii.size()) != t.particleCount) {
    throw TrajectoryError(indexPath.string() + ": radii and particle_count disagree");
  }
  if (!withRecords) return t;
  const fs::path binaryPath = fs::path(dir) / index.value("binary", "trajectory.bin");
  const std::size_t expected =
      t.frames.size() * static_cast<std::size_t>(t.particleCount) * kFloatsPerParticle;
  t.records.resize(expected);
  std::ifstream bin(binaryPath, std::ios::binary);
  if (!bin) throw TrajectoryError(binaryPath.string() + ": missing");
  bin.read(reinterpret_cast<char*>(t.records.data()),
           static_cast<std::streamsize>(expected * sizeof(float)));
  if (bin.gcount() != static_cast<std::streamsize>(expected * sizeof(float))) {
    throw TrajectoryError(binaryPath.string() + ": shorter than the index says (" +
                          std::to_string(t.frames.size()) + " frames)");
  }
  return t;
}

}  // namespace granudamp

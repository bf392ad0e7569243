#pragma once
// Trajectory files: DIR/trajectory.bin (frames of float32 particle records) and
// DIR/trajectory.json (the index: format, version, particles, cavity, excitation, per-frame
// time, phase, cavity displacement, floor contacts). Layout in docs/rendering.md.
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene.hpp"
#include "world.hpp"

namespace granudamp {

inline constexpr int kTrajectoryVersion = 1;
inline constexpr int kFloatsPerParticle = 10;  // position xyz, orientation wxyz, velocity xyz

// A trajectory that cannot be read (bad input). Failures to write one are std::runtime_error.
class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrajectoryFrame {
  double time = 0.0;       // s, from the start of the excitation
  double phase = 0.0;      // degrees, w t mod 360
  double cavityX = 0.0;    // m
  double cavityV = 0.0;    // m/s
  int floorContacts = 0;   // particles on the floor: centre within 1.05 r of it
  int floorOverlaps = 0;   // of those, overlapping it at this instant (a rattling bed has few)
};

struct Trajectory {
  int particleCount = 0;
  std::vector<float> radii;  // m
  double length = 0.0, height = 0.0, width = 0.0;  // m
  ExcitationMode mode = ExcitationMode::Base;
  double amplitude = 0.0, frequency = 0.0;
  std::vector<TrajectoryFrame> frames;
  std::vector<float> records;  // frames x particles x kFloatsPerParticle

  const float* frameRecords(std::size_t frame) const {
    return &records[frame * static_cast<std::size_t>(particleCount) * kFloatsPerParticle];
  }
};

// Streams frames to DIR/trajectory.bin; finish() writes the index (atomically, last). Any
// index of an earlier run in DIR is removed first, so it never describes the new binary.
class TrajectoryWriter {
 public:
  TrajectoryWriter(const std::string& dir, const Scene& scene);
  // Continues DIR/trajectory.bin from a checkpoint's position(): cut back to its length.
  TrajectoryWriter(const std::string& dir, const Scene& scene, const nlohmann::json& position);
  void append(const World& world);
  // Where the file stands, flushed (a checkpoint's record of it).
  nlohmann::json position();
  void finish();

 private:
  std::string dir_;
  Scene scene_;
  std::ofstream binary_;
  std::vector<TrajectoryFrame> frames_;
  std::vector<float> buffer_, radii_;
};

// Reads DIR; a missing file, a wrong format or an older version is a TrajectoryError.
// withRecords = false checks the index and the binary's size without reading the records.
Trajectory readTrajectory(const std::string& dir, bool withRecords = true);

// Particles whose centre is within `reach` radii of the floor (1.05: on the floor; 1: overlapping).
inline constexpr float kOnFloorReach = 1.05f;
int countNearFloor(const float* records, const std::vector<float>& radii, float reach);

}  // namespace granudamp

#pragma once
// Trajectory files: DIR/trajectory.bin (frames of float32 particle records) and
// DIR/trajectory.json (the index: format, version, particles, cavity, excitation and its
// direction, per-frame time, phase, cavity displacement, floor contacts), in the case's frame
// (x along L, y up) whichever way the engine ran the cavity. Layout in docs/rendering.md.
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene.hpp"
#include "world.hpp"

namespace granudamp {

// Version 2 names the drive's direction and the cavity's displacement along it; version 1
// (horizontal only, "cavity_x") is still read.
inline constexpr int kTrajectoryVersion = 2;
inline constexpr int kFloatsPerParticle = 10;  // position xyz, orientation wxyz, velocity xyz

// A trajectory that cannot be read (bad input). Failures to write one are std::runtime_error.
class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrajectoryFrame {
  double time = 0.0;       // s, from the start of the excitation
  double phase = 0.0;      // degrees, w t mod 360
  double cavityDisplacement = 0.0;  // m, along the drive's axis (x, or y for a vertical drive)
  double cavityVelocity = 0.0;      // m/s, along the same axis
  int floorContacts = 0;   // particles on the floor: centre within 1.05 r of it
  int floorOverlaps = 0;   // of those, overlapping it at this instant (a rattling bed has few)
};

struct Trajectory {
  int particleCount = 0;
  std::vector<float> radii;  // m
  double length = 0.0, height = 0.0, width = 0.0;  // m
  ExcitationMode mode = ExcitationMode::Base;
  DriveDirection direction = DriveDirection::Horizontal;
  double amplitude = 0.0, frequency = 0.0;
  std::vector<TrajectoryFrame> frames;
  std::vector<float> records;  // frames x particles x kFloatsPerParticle

  const float* frameRecords(std::size_t frame) const {
    return &records[frame * static_cast<std::size_t>(particleCount) * kFloatsPerParticle];
  }
  int driveAxis() const { return direction == DriveDirection::Vertical ? 1 : 0; }
  // m, the floor's y at frame k: a vertical drive carries it along.
  double floorHeight(std::size_t frame) const {
    return direction == DriveDirection::Vertical ? frames[frame].cavityDisplacement : 0.0;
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

// Particles whose centre is within `reach` radii of the floor at height floorY (m) (1.05: on
// the floor; 1: overlapping).
inline constexpr float kOnFloorReach = 1.05f;
int countNearFloor(const float* records, const std::vector<float>& radii, float reach,
                   double floorY);

}  // namespace granudamp

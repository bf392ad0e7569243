#pragma once
// The engine moves the cavity along its own x: one moving axis keeps the hot loops, the
// neighbour grid and the checkpoints as they are. A vertical drive runs the same cavity turned
// a quarter turn about z, gravity then along the engine's -x: the engine's x is the user's y
// (up), the engine's y is L - the user's x, z stays z. Everything the engine writes out (frames,
// diagnoses, touched walls) is turned back by DriveFrame.
#include <Eigen/Geometry>

#include "scene.hpp"
#include "types.hpp"

namespace granudamp {

// The scene the engine runs: the user's scene turned for a vertical drive (lengths, gravity);
// the same scene for a horizontal one.
Scene engineScene(const Scene& user);

// From the engine's frame to the user's (the lab frame of the case: x along L, y up).
class DriveFrame {
 public:
  DriveFrame(DriveDirection direction, double cavityLength)
      : vertical_(direction == DriveDirection::Vertical), length_(cavityLength) {}
  // The frame of a scene already turned by engineScene (its height is the user's L).
  static DriveFrame ofEngineScene(const Scene& engine) {
    return {engine.excitation.direction,
            engine.excitation.direction == DriveDirection::Vertical ? engine.cavity.height
                                                                    : engine.cavity.length};
  }
  bool vertical() const { return vertical_; }
  Vec3 position(const Vec3& engine) const {
    return vertical_ ? Vec3(length_ - engine.y(), engine.x(), engine.z()) : engine;
  }
  Vec3 vector(const Vec3& engine) const {  // velocities, spins, forces
    return vertical_ ? Vec3(-engine.y(), engine.x(), engine.z()) : engine;
  }
  // m, how far a centre at engine position `engine` is above the user's floor, the cavity
  // at X = cavityPosition (a vertical drive carries the floor; a horizontal one slides on it).
  double heightAboveFloor(const Vec3& engine, double cavityPosition) const {
    return vertical_ ? engine.x() - cavityPosition : engine.y();
  }
  // Body to user lab: the quarter turn after the engine's body-to-lab rotation.
  Eigen::Quaterniond orientation(const Eigen::Quaterniond& engine) const;
  // The user's wall of an engine wall (the order of kCavityWalls: -x, +x, -y, +y, -z, +z).
  int wall(int engineWall) const;
  unsigned wallMask(unsigned engineMask) const;

 private:
  bool vertical_;
  double length_;  // m, the user's L
};

// Hz: the frequency the run's periods count in (blocks, windows, frames): the drive's for a
// harmonic one, the band's lowest for a random one, the bare primary's natural frequency for
// a free decay.
double referenceFrequency(const Scene& scene);
// Hz: the fastest the drive or a further mode moves the system: the step must resolve its
// period.
double fastestFrequency(const Scene& scene);
// Hz, sqrt(k / M) / 2 pi of the bare primary (or of one mode).
double naturalFrequency(const StructureMode& primary);

}  // namespace granudamp

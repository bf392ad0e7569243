#include "drive_frame.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace granudamp {

Scene engineScene(const Scene& user) {
  if (user.excitation.direction == DriveDirection::Horizontal) return user;
  Scene s = user;
  std::swap(s.cavity.length, s.cavity.height);
  s.gravity = Vec3(user.gravity.y(), -user.gravity.x(), user.gravity.z());
  return s;
}

Eigen::Quaterniond DriveFrame::orientation(const Eigen::Quaterniond& engine) const {
  if (!vertical_) return engine;
  const Eigen::Quaterniond quarterTurn(Eigen::AngleAxisd(M_PI / 2.0, Vec3::UnitZ()));
  return quarterTurn * engine;
}

int DriveFrame::wall(int engineWall) const {
  if (!vertical_) return engineWall;
  // engine -x, +x: the floor and the ceiling; engine -y (user x = L), +y (user x = 0).
  constexpr int kUserWall[6] = {2, 3, 1, 0, 4, 5};
  return kUserWall[engineWall];
}

unsigned DriveFrame::wallMask(unsigned engineMask) const {
  unsigned mask = 0;
  for (int w = 0; w < 6; ++w) {
    if (engineMask & (1u << w)) mask |= 1u << wall(w);
  }
  return mask;
}

double naturalFrequency(const StructureMode& primary) {
  return std::sqrt(primary.stiffness / primary.mass) / (2.0 * M_PI);
}

double referenceFrequency(const Scene& scene) {
  if (scene.excitation.mode == ExcitationMode::Free) return naturalFrequency(scene.primary);
  if (scene.excitation.signal == SignalKind::Random) return scene.excitation.random.fLow;
  return scene.excitation.frequency;
}

double fastestFrequency(const Scene& scene) {
  double fastest = scene.excitation.mode == ExcitationMode::Free ? naturalFrequency(scene.primary)
                   : scene.excitation.signal == SignalKind::Random ? scene.excitation.random.fHigh
                                                                   : scene.excitation.frequency;
  // The step resolves every mode the engine integrates.
  for (const StructureMode& m : scene.primary.moreModes) {
    fastest = std::max(fastest, naturalFrequency(m));
  }
  return fastest;
}

}  // namespace granudamp

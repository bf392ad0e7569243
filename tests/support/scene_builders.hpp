#pragma once
// Small scenes for the engine tests, built directly (no case file).
#include <fenv.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "placement.hpp"
#include "scene.hpp"
#include "world.hpp"

namespace granudamp::testing {

// Table 1 acrylic resin; E and nu only enter the tangential stiffness ratio when kn is given.
inline Material acrylic() { return Material{1190.0, 3.2e9, 0.35}; }

// The paper's Table-1 scene: L = 58 mm, H = W = 38 mm, r = 3 mm acrylic, mu = 0.52,
// alpha = 0.077, kN = 1e7 / 1.3e7 N/m^1.5, dt = 2 us, base excitation a = 1 mm at 11.2 Hz.
inline Scene table1Scene(int count) {
  Scene s;
  s.cavity.material = acrylic();
  s.species = {Species{0.003, acrylic(), count}};
  s.contact.stiffnessParticle = 1.0e7;
  s.contact.stiffnessWall = 1.3e7;
  s.time.step = 2.0e-6;
  return s;
}

// cases/cantilever_two_modes.json's structure (docs/structures.md): a steel cantilever's first
// two bending modes, tip-normalized, the cavity at 0.95 L, each mode at `dampingRatio`.
inline PrimarySystem cantileverModes(double dampingRatio = 0.005) {
  const auto withRatio = [dampingRatio](StructureMode m) {
    m.damping = 2.0 * dampingRatio * std::sqrt(m.stiffness * m.mass);
    return m;
  };
  PrimarySystem p;
  static_cast<StructureMode&>(p) = withRatio({0.180712, 876.535, 0.0, 0.931178, 1.56598});
  p.moreModes = {withRatio({0.180712, 34425.0, 0.0, 0.761081, -0.867872})};
  return p;
}

// A large, still, gravity-free cavity with `count` Table-1 particles.
inline Scene isolatedScene(int count, double alpha = 0.0, double friction = 0.0) {
  Scene s;
  s.cavity = CavityGeometry{0.1, 0.1, 0.1, acrylic()};
  s.species = {Species{0.003, acrylic(), count}};
  s.contact.alpha = alpha;
  s.contact.friction = friction;
  s.contact.stiffnessParticle = 1.0e7;
  s.contact.stiffnessWall = 1.3e7;
  s.gravity = Vec3::Zero();
  s.excitation.mode = ExcitationMode::Prescribed;
  s.excitation.amplitude = 0.0;
  s.time.step = 1.0e-7;
  return s;
}

// A world whose particles start at the given positions and velocities.
inline World worldWith(const Scene& scene, const std::vector<Vec3>& positions,
                       const std::vector<Vec3>& velocities) {
  ParticleStore particles = placeParticles(scene);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    particles.position.col(static_cast<long>(i)) = positions[i];
    particles.velocity.col(static_cast<long>(i)) = velocities[i];
  }
  World world(scene, std::move(particles));
  world.setDrive(CavityDrive::Held);
  return world;
}

// Deterministic pseudo-random velocities in [-speed, speed] per axis.
inline void stir(World& world, double speed) {
  std::uint64_t state = 12345;
  auto& v = world.mutableParticles().velocity;
  for (long i = 0; i < v.size(); ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    v.data()[i] = speed * (static_cast<double>(state >> 11) * 0x1.0p-52 - 1.0);
  }
  world.refreshForces();
}

// One particle between the x walls of a cavity `length` long, its centre free to travel
// `clearance` between them: struck() says, step by step, whether a contact with either wall
// began since the last call (the centre past half the clearance from the cavity's middle).
class WallImpacts {
 public:
  WallImpacts(double length, double clearance) : length_(length), clearance_(clearance) {}
  bool struck(const World& world) {
    const double relative =
        world.particles().position(0, 0) - world.cavityPosition() - 0.5 * length_;
    const bool touchingNow = std::abs(relative) > 0.5 * clearance_;
    const bool began = touchingNow && !touching_;
    touching_ = touchingNow;
    return began;
  }

 private:
  double length_, clearance_;
  bool touching_ = false;
};

// Floating-point traps so a NaN or overflow stops where it appears (engine tests only; Mesa
// must run with traps masked).
class FloatingPointTraps {
 public:
  FloatingPointTraps() { feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW); }
  ~FloatingPointTraps() { fedisableexcept(FE_ALL_EXCEPT); }
};

}  // namespace granudamp::testing

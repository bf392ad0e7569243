#include "placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace granudamp {

namespace {

// Sites of a hexagonal close packing with neighbour distance 2 r (1 + kGap), kept kWallGap r
// from the walls; the jitter (kJitter r per axis) leaves every pair at least
// 2 r (kGap - 2 sqrt(3) kJitter) > 0 apart. Close packing holds about 40% more large spheres
// than a cubic lattice (Figure 8's 20 spheres of 6.5 mm in the 58 mm cavity need it).
constexpr double kGap = 0.02;
constexpr double kWallGap = 0.01;
constexpr double kJitter = 0.004;

std::vector<Vec3> latticeSites(const CavityGeometry& cavity, double r) {
  const double spacing = 2.0 * r * (1.0 + kGap);
  const double margin = r * (1.0 + kWallGap);
  const double rowStep = spacing * std::sqrt(3.0) / 2.0;     // between rows (z) in a layer
  const double layerStep = spacing * std::sqrt(2.0 / 3.0);   // between layers (y)
  const double top[3] = {cavity.length - margin, cavity.height - margin, cavity.width - margin};
  std::vector<Vec3> sites;
  for (int layer = 0; margin + layer * layerStep <= top[1]; ++layer) {
    // Layers alternate A, B: B is shifted by (s/2, rowStep/3) over the hollows of A; rows
    // within a layer alternate by s/2 (a triangular lattice).
    const double layerShiftZ = (layer % 2) * rowStep / 3.0;
    for (int row = 0; margin + layerShiftZ + row * rowStep <= top[2]; ++row) {
      const double rowShiftX = ((row + layer) % 2) * spacing / 2.0;
      for (int k = 0; margin + rowShiftX + k * spacing <= top[0]; ++k) {
        sites.emplace_back(margin + rowShiftX + k * spacing, margin + layer * layerStep,
                           margin + layerShiftZ + row * rowStep);
      }
    }
  }
  return sites;
}

// SplitMix64: a portable, bit-reproducible generator (std distributions are not portable).
std::uint64_t splitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double uniformSymmetric(std::uint64_t& state) {  // in [-1, 1)
  return static_cast<double>(splitMix64(state) >> 11) * 0x1.0p-52 - 1.0;
}

}  // namespace

int placementCapacity(const CavityGeometry& cavity, double maxRadius) {
  return static_cast<int>(latticeSites(cavity, maxRadius).size());
}

ParticleStore placeParticles(const Scene& scene) {
  double maxRadius = 0.0;
  int total = 0;
  for (const Species& s : scene.species) {
    maxRadius = std::max(maxRadius, s.radius);
    total += s.count;
  }
  ParticleStore particles;
  particles.resize(total);
  if (total == 0) return particles;
  const std::vector<Vec3> sites = latticeSites(scene.cavity, maxRadius);
  const int capacity = static_cast<int>(sites.size());
  if (total > capacity) {
    throw std::invalid_argument(std::to_string(total) + " particles of radius " +
                                std::to_string(maxRadius) + " m do not fit: the placement " +
                                "lattice holds " + std::to_string(capacity));
  }
  std::uint64_t rng = scene.seed;
  int index = 0;
  for (int s = 0; s < static_cast<int>(scene.species.size()); ++s) {
    const Species& species = scene.species[s];
    const double mass = sphereMass(species);
    for (int k = 0; k < species.count; ++k, ++index) {
      // Sites are generated floor up, so a partial bed starts as flat layers. A smaller
      // species sits at the bottom of its site.
      Vec3 p = sites[index];
      p.y() -= maxRadius - species.radius;
      for (int a = 0; a < 3; ++a) p[a] += kJitter * maxRadius * uniformSymmetric(rng);
      particles.position.col(index) = p;
      particles.radius[index] = species.radius;
      particles.mass[index] = mass;
      particles.invMass[index] = 1.0 / mass;
      particles.invInertia[index] = 1.0 / (0.4 * mass * species.radius * species.radius);
      particles.species[index] = s;
      particles.id[index] = index;
    }
  }
  return particles;
}

}  // namespace granudamp

#include "placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace granudamp {

namespace {

// Sites are 2 r (1 + kGap) apart and kWallGap r from the walls; the jitter (kJitter r per
// axis) leaves every pair at least 2 r (kGap - 2 sqrt(3) kJitter) > 0 apart.
constexpr double kGap = 0.05;
constexpr double kWallGap = 0.03;
constexpr double kJitter = 0.01;

struct Lattice {
  int sites[3];
  double spacing;
  double margin;
};

Lattice latticeFor(const CavityGeometry& cavity, double r) {
  Lattice lattice{};
  lattice.spacing = 2.0 * r * (1.0 + kGap);
  lattice.margin = r * (1.0 + kWallGap);
  const double extent[3] = {cavity.length, cavity.height, cavity.width};
  for (int a = 0; a < 3; ++a) {
    const double room = extent[a] - 2.0 * lattice.margin;
    lattice.sites[a] = room < 0.0 ? 0 : static_cast<int>(std::floor(room / lattice.spacing)) + 1;
  }
  return lattice;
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
  const Lattice lattice = latticeFor(cavity, maxRadius);
  return lattice.sites[0] * lattice.sites[1] * lattice.sites[2];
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
  const Lattice lattice = latticeFor(scene.cavity, maxRadius);
  const int capacity = lattice.sites[0] * lattice.sites[1] * lattice.sites[2];
  if (total > capacity) {
    throw std::invalid_argument(std::to_string(total) + " particles of radius " +
                                std::to_string(maxRadius) + " m do not fit: the cavity holds " +
                                std::to_string(capacity) + " on the placement lattice");
  }
  std::uint64_t rng = scene.seed;
  int index = 0;
  for (int s = 0; s < static_cast<int>(scene.species.size()); ++s) {
    const Species& species = scene.species[s];
    const double mass = species.material.density * 4.0 / 3.0 * M_PI * std::pow(species.radius, 3);
    for (int k = 0; k < species.count; ++k, ++index) {
      // Fill x, then z, then y (floor up), so a partial bed starts as flat layers.
      const int ix = index % lattice.sites[0];
      const int iz = (index / lattice.sites[0]) % lattice.sites[2];
      const int iy = index / (lattice.sites[0] * lattice.sites[2]);
      const int site[3] = {ix, iy, iz};
      // Smaller species sit at the bottom of their site so they start off the floor alike.
      for (int a = 0; a < 3; ++a) {
        const double centre = lattice.margin + site[a] * lattice.spacing;
        const double drop = a == 1 ? maxRadius - species.radius : 0.0;
        particles.position(a, index) = centre - drop + kJitter * maxRadius * uniformSymmetric(rng);
      }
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

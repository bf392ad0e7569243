#include "placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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

struct Lattice {
  double spacing, margin, rowStep, layerStep;
  double top[3];
  explicit Lattice(const CavityGeometry& cavity, double r)
      : spacing(2.0 * r * (1.0 + kGap)),
        margin(r * (1.0 + kWallGap)),
        rowStep(spacing * std::sqrt(3.0) / 2.0),     // between rows (z) in a layer
        layerStep(spacing * std::sqrt(2.0 / 3.0)),   // between layers (y)
        top{cavity.length - margin, cavity.height - margin, cavity.width - margin} {}

  // Layers alternate A, B: B is shifted by (s/2, rowStep/3) over the hollows of A; rows within
  // a layer alternate by s/2 (a triangular lattice).
  double layerShiftZ(std::int64_t layer) const { return layer % 2 == 1 ? rowStep / 3.0 : 0.0; }
  double rowShiftX(std::int64_t row, std::int64_t layer) const {
    return (row + layer) % 2 == 1 ? spacing / 2.0 : 0.0;
  }
  // How many of first, first + step, ... stay at or below last, the sum rounded as the sites'
  // coordinates are; capped at 2^50 (no cavity holds that many sites in memory anyway).
  static std::int64_t steps(double first, double step, double last) {
    if (!(first <= last)) return 0;
    const double estimate = std::floor((last - first) / step);
    if (!(estimate < 0x1.0p50)) return std::int64_t{1} << 50;
    auto n = static_cast<std::int64_t>(estimate);
    while (n > 0 && first + static_cast<double>(n) * step > last) --n;
    while (first + static_cast<double>(n + 1) * step <= last) ++n;
    return n + 1;
  }
  std::int64_t layers() const { return steps(margin, layerStep, top[1]); }
  std::int64_t rows(std::int64_t layer) const {
    return steps(margin + layerShiftZ(layer), rowStep, top[2]);
  }
  std::int64_t sitesInRow(std::int64_t row, std::int64_t layer) const {
    return steps(margin + rowShiftX(row, layer), spacing, top[0]);
  }
};

// The first `limit` sites, floor up. Only as many as are asked for are made: a fuzzed or
// mistyped cavity a million radii wide must not fill memory before the count is checked.
std::vector<Vec3> latticeSites(const Lattice& lattice, std::int64_t limit) {
  std::vector<Vec3> sites;
  sites.reserve(static_cast<std::size_t>(limit));
  for (std::int64_t layer = 0; layer < lattice.layers(); ++layer) {
    const std::int64_t rows = lattice.rows(layer);
    for (std::int64_t row = 0; row < rows; ++row) {
      const std::int64_t count = lattice.sitesInRow(row, layer);
      for (std::int64_t k = 0; k < count; ++k) {
        if (static_cast<std::int64_t>(sites.size()) == limit) return sites;
        sites.emplace_back(lattice.margin + lattice.rowShiftX(row, layer) + static_cast<double>(k) * lattice.spacing,
                           lattice.margin + static_cast<double>(layer) * lattice.layerStep,
                           lattice.margin + lattice.layerShiftZ(layer) + static_cast<double>(row) * lattice.rowStep);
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
  // Counted by the lattice's parities (a row's count depends only on its shift, a layer's row
  // count only on its own parity), in a double so that a huge cavity saturates instead of
  // overflowing.
  const Lattice lattice(cavity, maxRadius);
  const std::int64_t layers = lattice.layers();
  double total = 0.0;
  for (std::int64_t layerParity = 0; layerParity < 2 && layerParity < layers; ++layerParity) {
    const double layersOfParity = static_cast<double>((layers - layerParity + 1) / 2);
    const std::int64_t rows = lattice.rows(layerParity);
    for (std::int64_t rowParity = 0; rowParity < 2 && rowParity < rows; ++rowParity) {
      const double rowsOfParity = static_cast<double>((rows - rowParity + 1) / 2);
      total += layersOfParity * rowsOfParity *
               static_cast<double>(lattice.sitesInRow(rowParity, layerParity));
    }
  }
  return static_cast<int>(std::min(total, static_cast<double>(std::numeric_limits<int>::max())));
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
  const int capacity = placementCapacity(scene.cavity, maxRadius);
  if (total > capacity) {
    throw std::invalid_argument(std::to_string(total) + " particles of radius " +
                                std::to_string(maxRadius) + " m do not fit: the placement " +
                                "lattice holds " + std::to_string(capacity));
  }
  const std::vector<Vec3> sites = latticeSites(Lattice(scene.cavity, maxRadius), total);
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

#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace granudamp {

void NeighborList::configure(const CavityGeometry& cavity, double maxRadius, double skin) {
  cavity_ = cavity;
  skin_ = skin;
  cellSize_ = 2.0 * maxRadius + skin;
  const double extent[3] = {cavity.length, cavity.height, cavity.width};
  for (int a = 0; a < 3; ++a) {
    cells_[a] = std::max(1, static_cast<int>(std::floor(extent[a] / cellSize_)));
  }
  positionAtBuild_.resize(3, 0);
}

int NeighborList::cellIndex(const Vec3& p) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    // Cells are at least cellSize_ wide; a particle outside the cavity goes to a border cell.
    const double extent = a == 0 ? cavity_.length : (a == 1 ? cavity_.height : cavity_.width);
    const double width = extent / cells_[a];
    // Clamped as a double: a NaN or a far-away position must never reach the conversion to
    // int (undefined behaviour); the step's check then names the particle.
    const double cell = std::floor(p[a] / width);
    c[a] = cell >= 1.0 ? (cell < cells_[a] - 1 ? static_cast<int>(cell) : cells_[a] - 1) : 0;
  }
  return (c[2] * cells_[1] + c[1]) * cells_[0] + c[0];
}

void NeighborList::binParticles(const ParticleStore& particles, double cavityX) {
  const int n = particles.size();
  const int cellCount = cells_[0] * cells_[1] * cells_[2];
  cellOfParticle_.resize(n);
  cellStart_.assign(cellCount + 1, 0);
  const Vec3 origin(cavityX, 0.0, 0.0);
  for (int i = 0; i < n; ++i) {
    cellOfParticle_[i] = cellIndex(particles.position.col(i) - origin);
    ++cellStart_[cellOfParticle_[i] + 1];
  }
  for (int c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
  particlesByCell_.resize(n);
  std::vector<int>& fill = oldOffsets_;  // a cursor here; rebuild() refills it
  fill.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (int i = 0; i < n; ++i) particlesByCell_[fill[cellOfParticle_[i]]++] = i;
}

const std::vector<int>& NeighborList::cellOrder(const ParticleStore& particles, double cavityX) {
  binParticles(particles, cavityX);
  return particlesByCell_;
}

void NeighborList::renumber(const std::vector<int>& newIndexOf) {
  kept_.clear();
  const int n = static_cast<int>(offsets.size()) - 1;
  for (int i = 0; i < n; ++i) {
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      if (!touching[k]) continue;
      KeptContact c{newIndexOf[i], newIndexOf[neighbors[k]], history[k]};
      if (c.i > c.j) {  // the pair's first particle is the other one now: flip i's view
        std::swap(c.i, c.j);
        c.history.spring = -c.history.spring;
        c.history.tangentialForce = -c.history.tangentialForce;
      }
      kept_.push_back(c);
    }
  }
  std::sort(kept_.begin(), kept_.end(), [](const KeptContact& a, const KeptContact& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  std::fill(offsets.begin(), offsets.end(), 0);
  neighbors.clear();
  history.clear();
  touching.clear();
  for (const KeptContact& c : kept_) {
    ++offsets[c.i + 1];
    neighbors.push_back(c.j);
    history.push_back(c.history);
    touching.push_back(1);
  }
  for (int i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  stale_ = true;  // the pairs out of contact are gone: rebuild before use
}

void NeighborList::rebuild(const ParticleStore& particles, double cavityX) {
  const int n = particles.size();
  binParticles(particles, cavityX);

  std::swap(oldOffsets_, offsets);
  std::swap(oldNeighbors_, neighbors);
  std::swap(oldHistory_, history);
  std::swap(oldTouching_, touching);
  const bool haveOld = static_cast<int>(oldOffsets_.size()) == n + 1;

  offsets.assign(n + 1, 0);
  neighbors.clear();
  history.clear();
  for (int i = 0; i < n; ++i) {
    const int cell = cellOfParticle_[i];
    const int cx = cell % cells_[0];
    const int cy = (cell / cells_[0]) % cells_[1];
    const int cz = cell / (cells_[0] * cells_[1]);
    const Vec3 pi = particles.position.col(i);
    const std::size_t rowStart = neighbors.size();
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= cells_[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= cells_[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx;
          if (x < 0 || x >= cells_[0]) continue;
          const int c = (z * cells_[1] + y) * cells_[0] + x;
          for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
            const int j = particlesByCell_[k];
            if (j <= i) continue;
            const double reach = particles.radius[i] + particles.radius[j] + skin_;
            if ((particles.position.col(j) - pi).squaredNorm() < reach * reach) {
              neighbors.push_back(j);
            }
          }
        }
      }
    }
    std::sort(neighbors.begin() + static_cast<long>(rowStart), neighbors.end());
    offsets[i + 1] = static_cast<int>(neighbors.size());
  }
  history.assign(neighbors.size(), ContactHistory{});
  touching.assign(neighbors.size(), 0);
  if (haveOld) carryHistory(n);
  indexEntries();
  positionAtBuild_ = particles.position;
  cavityXAtBuild_ = cavityX;
  stale_ = false;
  ++rebuildCount;
}

// Both rows are sorted by j, so a merge finds the survivors.
void NeighborList::carryHistory(int n) {
  for (int i = 0; i < n; ++i) {
    int o = oldOffsets_[i];
    const int oEnd = oldOffsets_[i + 1];
    for (int k = offsets[i]; k < offsets[i + 1] && o < oEnd; ++k) {
      while (o < oEnd && oldNeighbors_[o] < neighbors[k]) ++o;
      if (o < oEnd && oldNeighbors_[o] == neighbors[k] && oldTouching_[o]) {
        history[k] = oldHistory_[o];
        touching[k] = 1;
      }
    }
  }
}

void NeighborList::indexEntries() {
  const int n = std::max(0, static_cast<int>(offsets.size()) - 1);
  const int entries = static_cast<int>(neighbors.size());
  first.resize(neighbors.size());
  for (int i = 0; i < n; ++i) {
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) first[k] = i;
  }
  // A counting sort by the second particle, stable: each particle's entries in entry order.
  incomingOffsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const int j : neighbors) ++incomingOffsets[j + 1];
  for (int j = 0; j < n; ++j) incomingOffsets[j + 1] += incomingOffsets[j];
  incomingSlot.resize(neighbors.size());
  std::vector<int>& fill = oldOffsets_;  // a cursor here; the next rebuild refills it
  fill.assign(incomingOffsets.begin(), incomingOffsets.begin() + n);
  for (int k = 0; k < entries; ++k) incomingSlot[k] = fill[neighbors[k]]++;
  // No entry has been evaluated in this order: all apart until the contact stage says.
  push.assign(static_cast<std::size_t>(kPushDoubles) * neighbors.size(), 0.0);
  pushIncoming.assign(push.size(), 0.0);
}

void NeighborList::save(ByteWriter& out) const {
  out.values(offsets);
  out.values(neighbors);
  out.values(history);
  out.values(touching);
  out.value(rebuildCount);
  out.matrix(positionAtBuild_);
  out.value(cavityXAtBuild_);
  out.value(stale_);
}

void NeighborList::load(ByteReader& in) {
  in.values(offsets);
  in.values(neighbors);
  in.values(history);
  in.values(touching);
  rebuildCount = in.value<long>();
  in.matrix(positionAtBuild_);
  cavityXAtBuild_ = in.value<double>();
  stale_ = in.value<bool>();
  if (neighbors.size() != history.size() || neighbors.size() != touching.size() ||
      (!offsets.empty() && static_cast<std::size_t>(offsets.back()) != neighbors.size())) {
    in.fail("holds an inconsistent neighbour list");
  }
  for (const int j : neighbors) {
    if (j < 0 || j + 1 >= static_cast<int>(offsets.size())) {
      in.fail("holds an inconsistent neighbour list");
    }
  }
  // The pushes of the saved step were summed already; the next evaluation writes those of the
  // entries it evaluates, and every other entry is apart.
  indexEntries();
}

}  // namespace granudamp

#pragma once
// Verlet neighbour list with a skin, built from a cell grid over the cavity (O(N)), rebuilt
// only when some particle has moved more than half the skin since the last build. The list's
// entries are the pair contacts: each keeps its history and its push (contact_stage.hpp) in
// place from one rebuild to the next, and a rebuild carries the history into the new order.
#include <vector>

#include "contact_kernel.hpp"
#include "contact_stage.hpp"
#include "state_bytes.hpp"
#include "particle_store.hpp"
#include "scene.hpp"

namespace granudamp {

class NeighborList {
 public:
  // skin: m; the cell size is the largest contact distance plus the skin.
  void configure(const CavityGeometry& cavity, double maxRadius, double skin);

  // The rebuild test: a rebuild is due when the list is stale (renumbered, or made for other
  // particles) or some particle has moved more than half the skin since the build. Displacements
  // count in the cavity frame: moving everything with the cavity changes no distance, so the
  // box's own oscillation does not force rebuilds. (The step's first pass over the particles
  // makes the test as it drifts them.)
  bool stale(const Matrix3X& position) const {
    return stale_ || position.cols() != positionAtBuild_.cols();
  }
  const Matrix3X& positionAtBuild() const { return positionAtBuild_; }
  double cavityXAtBuild() const { return cavityXAtBuild_; }
  double rebuildLimit() const { return 0.25 * skin_ * skin_; }  // m^2, (skin / 2)^2
  // cavityX: the cavity's x offset in the lab frame (the grid moves with it).
  void rebuild(const ParticleStore& particles, double cavityX);
  // The particles in cell order (cells x fastest, then y, z; by index within a cell):
  // order[new index] = old index.
  const std::vector<int>& cellOrder(const ParticleStore& particles, double cavityX);
  // After the particles were renumbered (newIndexOf[old] = new): keeps the pairs in contact
  // with their history (a pair whose ends swap roles has its tangential state negated), so
  // that the next rebuild carries it over. Entries out of contact are dropped, so the list
  // needs that rebuild (stale() says so) before forces are computed from it.
  void renumber(const std::vector<int>& newIndexOf);
  // The list, its histories and what the next rebuild test compares against (a checkpoint);
  // load() takes what save() wrote into a list configured for the same scene.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

  // Half list in compressed rows: the neighbours j > i of particle i are
  // neighbors[offsets[i] .. offsets[i+1]), sorted, each with its contact history.
  std::vector<int> offsets;
  std::vector<int> neighbors;
  std::vector<int> first;  // entry k's row: the pair is (first[k], neighbors[k])
  std::vector<ContactHistory> history;
  std::vector<unsigned char> touching;  // 1 while the pair is in contact (compact, hot)
  // kPushDoubles an entry: the force and torque arm of the last evaluation, zero while apart,
  // where the first particle reads it (in its row)...
  std::vector<double> push;
  // ...and again where the second reads it: the entries that list particle j as the second
  // of the pair have the slots [incomingOffsets[j], incomingOffsets[j+1]), in entry order;
  // entry k's is incomingSlot[k]. Both sums then read their pushes in a row.
  std::vector<int> incomingOffsets;
  std::vector<int> incomingSlot;
  std::vector<double> pushIncoming;
  long rebuildCount = 0;

 private:
  int cellIndex(const Vec3& positionInCavity) const;
  // Counting sort into cells: fills cellOfParticle_, cellStart_, particlesByCell_.
  void binParticles(const ParticleStore& particles, double cavityX);
  // The history and touching flags of the entries that were in contact in the old list (the
  // old* scratch, n particles) carried over to theirs in the new one.
  void carryHistory(int n);
  // first, the incoming slots and cleared pushes from offsets and neighbors.
  void indexEntries();

  CavityGeometry cavity_;
  double skin_ = 0.0;
  double cellSize_ = 0.0;
  int cells_[3] = {1, 1, 1};
  Matrix3X positionAtBuild_;
  double cavityXAtBuild_ = 0.0;
  bool stale_ = false;  // renumbered since the last build
  // Scratch kept between rebuilds so that steady state does not allocate.
  std::vector<int> cellStart_, cellOfParticle_, particlesByCell_;
  std::vector<int> oldOffsets_, oldNeighbors_;
  std::vector<ContactHistory> oldHistory_;
  std::vector<unsigned char> oldTouching_;
  struct KeptContact {
    int i, j;
    ContactHistory history;
  };
  std::vector<KeptContact> kept_;
};

}  // namespace granudamp

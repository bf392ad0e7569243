#pragma once
// A batch's tally: its dissipation by ledger block, the contacts' touching flags, the worst
// overlap and the walls' force on the cavity. Part of the contact stages on lanes
// (contact_stage_kernel.hpp, whose rules hold here).
#include "contact_batch_kernel.hpp"

namespace granudamp::GRANUDAMP_LANE_ISA {

// A stage's tally of one batch, in contact order (contact_stage.hpp). The ledger block's
// sums are held in registers while its contacts last (a store and a load a contact would
// chain each addition to the last through memory).
template <class Model>
class BlockBooks {
 public:
  explicit BlockBooks(DissipationSums* blocks) : blocks_(blocks) {}
  ~BlockBooks() { flush(); }
  BlockBooks(const BlockBooks&) = delete;
  BlockBooks& operator=(const BlockBooks&) = delete;

  [[gnu::always_inline]] void book(const ContactLanes& b, int l, int particle) {
    const int block = particle / kLedgerBlock;
    if (block != block_) {
      flush();
      block_ = block;
      sums_ = blocks_[block];
    }
    if constexpr (Model::kDamping) sums_.normalDamping += b.dampingWork[l];
    if constexpr (Model::kTangential != TangentialModel::None) sums_.friction += b.frictionWork[l];
  }

 private:
  void flush() {
    if (block_ >= 0) blocks_[block_] = sums_;
  }
  DissipationSums* blocks_;
  DissipationSums sums_;
  int block_ = -1;
};

// The contact-by-contact loop's rule: a division only for a new worst contact.
[[gnu::always_inline]] inline void raiseWorst(StageTally& t, double delta, double size, int i,
                                              int other) {
  if (delta > t.worstRatio * size) {
    t.worstRatio = delta / size;
    t.worstI = i;
    t.worstJ = other;
    t.worstDelta = delta;
  }
}

template <class Model>
void tallyPairs(const ContactLanes& b, const BatchIndex& at, int count, const double* radius,
                unsigned char* touching, StageTally& t) {
  BlockBooks<Model> books(t.blocks);
  for (int l = 0; l < count; ++l) {
    const int i = at.i[l], j = at.j[l];
    books.book(b, l, i);
    const double delta = b.delta[l];
    touching[at.record[l]] = delta > 0.0;
    if (!(delta > 0.0)) continue;
    const double ri = radius[i], rj = radius[j];
    raiseWorst(t, delta, rj < ri ? rj : ri, i, j);  // std::min's choice
  }
}

template <class Model>
void tallyWalls(const ContactLanes& b, const BatchIndex& at, int count, const double* radius,
                unsigned char* touching, StageTally& t) {
  BlockBooks<Model> books(t.blocks);
  for (int l = 0; l < count; ++l) {
    const int i = at.i[l], wall = at.j[l];
    books.book(b, l, i);
    const double delta = b.delta[l];
    const auto bit = static_cast<unsigned char>(1u << wall);
    if (!(delta > 0.0)) {
      touching[i] = static_cast<unsigned char>(touching[i] & ~bit);
      continue;
    }
    touching[i] = static_cast<unsigned char>(touching[i] | bit);
    t.wallsTouched |= bit;
    raiseWorst(t, delta, radius[i], i, -(wall + 1));
    if (i != t.wallParticle) {
      t.wallForceX[t.wallForces++] = 0.0;
      t.wallParticle = i;
    }
    t.wallForceX[t.wallForces - 1] += b.forceX[l];
  }
}

}  // namespace granudamp::GRANUDAMP_LANE_ISA

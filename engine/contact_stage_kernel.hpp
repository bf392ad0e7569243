#pragma once
// The contact stages on lanes: which contacts a step evaluates, and a batch's gather, law and
// scatter, straight from the particles' and the contacts' columns. Included only by the
// kernel's translation units after contact_lanes_kernel.hpp (same namespace, same rules: no
// inline function another unit could share, no contraction into fused multiply-adds). The
// geometry is the arithmetic of a contact-by-contact loop in its order (x^2 + y^2 first, then
// z^2; the cross products as Eigen writes them), so that every instruction set gives the same
// bits and the stages give those of the loops they replaced.
// By stage: contact_select_kernel.hpp (which contacts), contact_batch_kernel.hpp (a batch's
// gather, law and scatter), contact_tally_kernel.hpp (a batch's sums and flags), and
// particle_pass_kernel.hpp (the particles' stages); here, a stage's loop over its batches.
#include "contact_batch_kernel.hpp"
#include "contact_select_kernel.hpp"
#include "contact_stage.hpp"
#include "contact_tally_kernel.hpp"
#include "particle_pass_kernel.hpp"

namespace granudamp::GRANUDAMP_LANE_ISA {

// The lanes' coefficients once for a stage whose contacts all have table row 0.
inline void fillCoefficients(const CoefficientTable& table, ContactLanes& b) {
  int row[ContactLanes::kWidth] = {};
  loadCoefficients(table, row, ContactLanes::kWidth, b);
}

template <class Model, class Real>
void pairStage(const ParticleColumns& p, const CoefficientTable& table, const PairColumns& c,
               int begin, int end, int* active, ContactLanes& b, double dt, double slipVelocity,
               StageTally& tally) {
  if (table.speciesCount == 1) fillCoefficients(table, b);
  const int count = selectPairs(p, c, begin, end, active);
  for (int s = 0; s < count; s += ContactLanes::kWidth) {
    const int batch = count - s < ContactLanes::kWidth ? count - s : ContactLanes::kWidth;
    BatchIndex at{};  // zeroed past the padding: GCC cannot see the reads stay below it
    for (int l = 0; l < paddedCount(batch); ++l) {
      const int k = active[s + (l < batch ? l : batch - 1)];
      at.record[l] = k;
      at.i[l] = c.first[k];
      at.j[l] = c.second[k];
      at.second[l] = c.incomingSlot[k];
    }
    evaluatePairBatch<Model, Real>(p, table, c, at, batch, b, dt, slipVelocity);
    tallyPairs<Model>(b, at, batch, p.radius, c.touching, tally);
  }
}

template <class Model, class Real>
void wallStage(const ParticleColumns& p, const CoefficientTable& table, const WallColumns& w,
               int begin, int end, int* active, char* outside, ContactLanes& b, double dt,
               double slipVelocity, StageTally& tally) {
  if (table.speciesCount == 1) fillCoefficients(table, b);
  const int count = selectWalls(p, w, begin, end, active, outside);
  for (int s = 0; s < count; s += ContactLanes::kWidth) {
    const int batch = count - s < ContactLanes::kWidth ? count - s : ContactLanes::kWidth;
    BatchIndex at{};  // zeroed past the padding: GCC cannot see the reads stay below it
    for (int l = 0; l < paddedCount(batch); ++l) {
      const int contact = active[s + (l < batch ? l : batch - 1)];
      at.i[l] = contact >> 3;
      at.j[l] = contact & 7;  // the wall
      at.record[l] = 6 * at.i[l] + at.j[l];
    }
    evaluateWallBatch<Model, Real>(p, table, w, at, batch, b, dt, slipVelocity);
    tallyWalls<Model>(b, at, batch, p.radius, w.touching, tally);
  }
}

template <class Real, std::size_t... I>
constexpr lane_isa::PairStageTable pairStages(std::index_sequence<I...>) {
  return {&pairStage<std::variant_alternative_t<I, AnyContactModel>, Real>...};
}
template <class Real, std::size_t... I>
constexpr lane_isa::WallStageTable wallStages(std::index_sequence<I...>) {
  return {&wallStage<std::variant_alternative_t<I, AnyContactModel>, Real>...};
}

inline constexpr auto kModels = std::make_index_sequence<std::variant_size_v<AnyContactModel>>{};
inline constexpr lane_isa::StageTables kStages = {
    {pairStages<double>(kModels), pairStages<float>(kModels)},
    {wallStages<double>(kModels), wallStages<float>(kModels)},
    {&advanceParticles<false>, &advanceParticles<true>},
    {&finishParticles<false>, &finishParticles<true>},
};

}  // namespace granudamp::GRANUDAMP_LANE_ISA

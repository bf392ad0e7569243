#include "contact_forces.hpp"

#include <algorithm>
#include <cmath>

#include "team.hpp"

namespace granudamp {

namespace {

static_assert(sizeof(ContactHistory) == kHistoryDoubles * sizeof(double),
              "the stages read a contact's history as doubles");
static_assert(sizeof(PairCoefficients) == kCoefficientDoubles * sizeof(double),
              "the stages read the coefficients as doubles");

template <TangentialModel T, bool R>
AnyContactModel modelWith(bool damping) {
  return damping ? AnyContactModel{ContactModel<true, T, R>{}}
                 : AnyContactModel{ContactModel<false, T, R>{}};
}

struct Range {
  int begin, end;  // [begin, end)
};

ParticleColumns particleColumns(const ParticleStore& p) {
  return ParticleColumns{p.position.data(), p.velocity.data(), p.angularVelocity.data(),
                         p.radius.data(), p.species.data()};
}

CoefficientTable tableOf(const std::vector<PairCoefficients>& rows, int speciesCount) {
  return CoefficientTable{reinterpret_cast<const double*>(rows.data()), speciesCount};
}

// The ledger blocks of particles [owned.begin, owned.end), zeroed for a stage's sums.
DissipationSums* clearedBlocks(StepContext& c, Range owned) {
  DissipationSums* blocks = c.blockSums.data();
  for (int b = owned.begin / kLedgerBlock; b < ledgerBlocks(owned.end); ++b) blocks[b] = {};
  return blocks;
}

// The stage's dissipation into the ledger, block by block.
template <class Model>
void bookBlocks(StepContext& c) {
  for (const DissipationSums& b : c.blockSums) {
    bookDissipation<Model>(c.ledger, b.normalDamping, b.friction);
  }
}

// The overlap records of the threads, in thread order by the loop's own rule; `size` is the
// length the record's ratio was taken against.
template <class Size>
void foldWorst(StepContext& c, const Size& size) {
  WorstOverlap worst = c.worst;
  for (const ContactScratch& s : c.team) {
    if (s.worst.i >= 0 && s.worstDelta > worst.ratio * size(s.worst)) worst = s.worst;
  }
  c.worst = worst;
}

// A thread's tally into its scratch: the overlap record, the walls' part.
void keepTally(const StageTally& tally, ContactScratch& s) {
  s.worst = WorstOverlap{tally.worstRatio, tally.worstI, tally.worstJ};
  s.worstDelta = tally.worstDelta;
  s.wallForces = tally.wallForces;
  s.wallsTouched = tally.wallsTouched;
}

// Thread t's rows through the lanes (contact_stage.hpp): each contact writes its history and
// push in place, and no particle is touched; each particle sums its pushes after every
// thread's rows (World::finish).
template <class Model>
void pairContactsOf(StepContext& c, int t, const StageKernels& kernels) {
  NeighborList& list = c.neighbors;
  ContactScratch& s = c.team[t];
  const Range rows{c.bounds[t], c.bounds[t + 1]};
  const PairColumns pairs{list.first.data(),
                          list.neighbors.data(),
                          list.touching.data(),
                          reinterpret_cast<double*>(list.history.data()),
                          list.push.data(),
                          list.incomingSlot.data(),
                          list.pushIncoming.data()};
  StageTally tally{clearedBlocks(c, rows)};
  const bool listed = !list.offsets.empty();  // a world without particles has no list
  kernels.pairs(particleColumns(c.particles),
                tableOf(c.coefficients.pair, c.coefficients.speciesCount), pairs,
                listed ? list.offsets[rows.begin] : 0, listed ? list.offsets[rows.end] : 0,
                s.active.data(), s.lanes, c.dt, c.slipVelocity, tally);
  keepTally(tally, s);
}

// Particles [owned.begin, owned.end) against the walls, like the pairs; the tally keeps each
// touching particle's x force on the walls (for the cavity).
template <class Model>
void wallContactsOf(StepContext& c, Range owned, const StageKernels& kernels,
                    ContactScratch& s) {
  WallContacts& walls = c.walls;
  const CavityGeometry& cavity = c.cavity;
  const WallColumns columns{walls.touching.data(),
                            reinterpret_cast<double*>(walls.history.data()),
                            walls.push.data(),
                            {cavity.length, cavity.height, cavity.width},
                            {c.primary.position, 0.0, 0.0},
                            {c.primary.velocity, 0.0, 0.0}};  // half step, like the particles'
  StageTally tally{clearedBlocks(c, owned)};
  tally.wallForceX = s.wallForceX.data();
  kernels.walls(particleColumns(c.particles),
                tableOf(c.coefficients.wall, c.coefficients.speciesCount), columns, owned.begin,
                owned.end, s.active.data(), walls.outside.data(), s.wallLanes, c.dt,
                c.slipVelocity, tally);
  keepTally(tally, s);
}

template <class Model>
void pairContacts(StepContext& c, const StageKernels& kernels) {
  onTeam(static_cast<int>(c.team.size()), [&](int t) { pairContactsOf<Model>(c, t, kernels); });
  const ParticleStore& p = c.particles;
  foldWorst(c, [&](const WorstOverlap& w) { return std::min(p.radius[w.i], p.radius[w.j]); });
  bookBlocks<Model>(c);
}

template <class Model>
void wallContacts(StepContext& c, const StageKernels& kernels) {
  onTeam(static_cast<int>(c.team.size()), [&](int t) {
    wallContactsOf<Model>(c, Range{c.bounds[t], c.bounds[t + 1]}, kernels, c.team[t]);
  });
  foldWorst(c, [&](const WorstOverlap& w) { return c.particles.radius[w.i]; });
  double wallForceX = 0.0;
  for (const ContactScratch& part : c.team) {
    c.walls.touched |= part.wallsTouched;
    for (int k = 0; k < part.wallForces; ++k) wallForceX += part.wallForceX[k];
  }
  c.wallForceX = wallForceX;
  bookBlocks<Model>(c);
}

}  // namespace

AnyContactModel selectContactModel(const ContactSettings& contact) {
  const TangentialModel tangential =
      contact.friction > 0.0 ? contact.tangential : TangentialModel::None;
  const bool damping = contact.alpha > 0.0;
  const bool rotation = tangential != TangentialModel::None && contact.rotation;
  switch (tangential) {
    case TangentialModel::Mindlin:
      return rotation ? modelWith<TangentialModel::Mindlin, true>(damping)
                      : modelWith<TangentialModel::Mindlin, false>(damping);
    case TangentialModel::Sliding:
      return rotation ? modelWith<TangentialModel::Sliding, true>(damping)
                      : modelWith<TangentialModel::Sliding, false>(damping);
    case TangentialModel::None:
      break;
  }
  return modelWith<TangentialModel::None, false>(damping);
}

void addPairContacts(const AnyContactModel& model, const StageKernels& kernels,
                     StepContext& context) {
  std::visit([&](auto m) { pairContacts<decltype(m)>(context, kernels); }, model);
}

void addWallContacts(const AnyContactModel& model, const StageKernels& kernels,
                     StepContext& context) {
  std::visit([&](auto m) { wallContacts<decltype(m)>(context, kernels); }, model);
}

}  // namespace granudamp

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

// A stage's record of its largest overlap, raised contact by contact in contact order.
struct OverlapRecord {
  WorstOverlap worst;
  double delta = 0.0;  // m

  void raise(double overlap, double size, int i, int other) {
    if (overlap > worst.ratio * size) {  // a division only for a new worst contact
      worst = WorstOverlap{overlap / size, i, other};
      delta = overlap;
    }
  }
  void keepIn(ContactScratch& s) const {
    s.worst = worst;
    s.worstDelta = delta;
  }
};

// Thread t's rows: the entries in contact (or in contact at the last evaluation) through the
// lanes, 64 at a time, each writing its history and push in place; then, in entry order, the
// ledger, the touching flags and the overlap record. No particle is touched: each
// particle sums its pushes after every thread's rows (World::finish).
template <class Model>
void pairContactsOf(StepContext& c, int t, const StageKernels& kernels) {
  NeighborList& list = c.neighbors;
  ContactScratch& s = c.team[t];
  const Range rows{c.bounds[t], c.bounds[t + 1]};
  DissipationSums* blocks = clearedBlocks(c, rows);
  const ParticleColumns particles = particleColumns(c.particles);
  const PairColumns pairs{list.first.data(), list.neighbors.data(), list.touching.data(),
                          reinterpret_cast<double*>(list.history.data()), list.push.data()};
  const CoefficientTable table = tableOf(c.coefficients.pair, c.coefficients.speciesCount);
  const bool listed = !list.offsets.empty();  // a world without particles has no list
  const int count = kernels.selectPairs(particles, pairs, listed ? list.offsets[rows.begin] : 0,
                                        listed ? list.offsets[rows.end] : 0, s.active.data());
  ContactLanes& lanes = s.lanes;
  if (table.speciesCount == 1) fillCoefficients(lanes, c.coefficients.pair[0]);
  const Eigen::VectorXd& radius = c.particles.radius;
  OverlapRecord record;
  for (int b = 0; b < count; b += ContactLanes::kWidth) {
    const int* active = s.active.data() + b;
    const int batch = std::min(ContactLanes::kWidth, count - b);
    kernels.pairBatch(particles, table, pairs, active, batch, lanes, c.dt, c.slipVelocity);
    for (int l = 0; l < batch; ++l) {
      const int k = active[l];
      const int i = list.first[k];
      lanes.book<Model>(l, blocks[i / kLedgerBlock]);
      const double delta = lanes.delta[l];
      list.touching[k] = delta > 0.0;
      if (!(delta > 0.0)) continue;
      const int j = list.neighbors[k];
      record.raise(delta, std::min(radius[i], radius[j]), i, j);
    }
  }
  record.keepIn(s);
}

// Particles [owned.begin, owned.end) against the walls, like the pairs: the slots in contact
// through the lanes, then in slot order the ledger, the touching bits, the overlap record,
// and each touching particle's x force on the walls (for the cavity).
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
  const ParticleColumns particles = particleColumns(c.particles);
  const CoefficientTable table = tableOf(c.coefficients.wall, c.coefficients.speciesCount);
  DissipationSums* blocks = clearedBlocks(c, owned);
  const int count = kernels.selectWalls(particles, columns, owned.begin, owned.end,
                                        s.active.data(), walls.outside.data());
  ContactLanes& lanes = s.wallLanes;
  if (table.speciesCount == 1) fillCoefficients(lanes, c.coefficients.wall[0]);
  s.wallForceX.clear();
  unsigned touched = 0;
  OverlapRecord record;
  int particle = -1;  // the particle whose x force is being summed
  double forceX = 0.0;
  for (int b = 0; b < count; b += ContactLanes::kWidth) {
    const int* active = s.active.data() + b;
    const int batch = std::min(ContactLanes::kWidth, count - b);
    kernels.wallBatch(particles, table, columns, active, batch, lanes, c.dt, c.slipVelocity);
    for (int l = 0; l < batch; ++l) {
      const int i = active[l] >> 3, wall = active[l] & 7;  // wallContact(i, wall)
      lanes.book<Model>(l, blocks[i / kLedgerBlock]);
      const double delta = lanes.delta[l];
      const auto bit = static_cast<unsigned char>(1u << wall);
      unsigned char& touching = walls.touching[i];
      if (!(delta > 0.0)) {
        touching = static_cast<unsigned char>(touching & ~bit);
        continue;
      }
      touching |= bit;
      touched |= bit;
      record.raise(delta, c.particles.radius[i], i, -(wall + 1));
      if (i != particle) {
        if (particle >= 0) s.wallForceX.push_back(forceX);
        particle = i;
        forceX = 0.0;
      }
      forceX += lanes.forceX[l];
    }
  }
  if (particle >= 0) s.wallForceX.push_back(forceX);
  record.keepIn(s);
  s.wallsTouched = touched;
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
    for (const double fx : part.wallForceX) wallForceX += fx;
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

#include "contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "team.hpp"

namespace granudamp {

namespace {

template <TangentialModel T, bool R>
AnyContactModel modelWith(bool damping) {
  return damping ? AnyContactModel{ContactModel<true, T, R>{}}
                 : AnyContactModel{ContactModel<false, T, R>{}};
}

// Where each lane's contact came from: the history entry, the particle, and the other end
// (a particle, or a wall's number).
struct LaneSource {
  int entry, i, other;
};
using LaneSources = std::array<LaneSource, ContactLanes::kWidth>;

// Sums of one particle's contacts, added to its force and torque once its contacts are done
// (a contact-by-contact loop's order, so that the sums round the same).
struct RunningSum {
  int particle = -1;
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

struct Range {
  int begin, end;  // [begin, end)
};

// Rows [rows.begin, rows.end): every pair in contact, or in contact at the previous step,
// goes into a lane; flush(count) takes each full batch and the last one. With one species
// the lanes' coefficients are filled once.
template <class Model, class Flush>
void gatherPairs(StepContext& c, Range rows, ContactLanes& lanes, LaneSources& source,
                 Flush&& flush) {
  const ParticleStore& p = c.particles;
  const NeighborList& list = c.neighbors;
  const int speciesCount = c.coefficients.speciesCount;
  const bool oneSpecies = speciesCount == 1;
  if (oneSpecies) fillCoefficients(lanes, c.coefficients.pair[0]);
  const Matrix3X& position = p.position;
  const Matrix3X& velocity = p.velocity;
  const Matrix3X& spin = p.angularVelocity;
  int count = 0;
  for (int i = rows.begin; i < rows.end; ++i) {
    const Vec3 pi = position.col(i);
    const Vec3 vi = velocity.col(i);
    const Vec3 wi = Model::kRotation ? Vec3(spin.col(i)) : Vec3::Zero();
    const double ri = p.radius[i];
    const PairCoefficients* coefficients = &c.coefficients.pair[p.species[i] * speciesCount];
    for (int k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const int j = list.neighbors[k];
      const Vec3 d = position.col(j) - pi;
      const double rj = p.radius[j];
      const double reach = ri + rj;
      const double dist2 = d.squaredNorm();
      if (dist2 >= reach * reach && !list.touching[k]) continue;
      const double dist = std::sqrt(dist2);
      const Vec3 normal = d / dist;
      Vec3 vRel = vi - velocity.col(j);
      if constexpr (Model::kRotation) {
        vRel += wi.cross(ri * normal) + Vec3(spin.col(j)).cross(rj * normal);
      }
      // reach - dist <= 0: the contact has just ended; the kernel releases its history.
      if (!oneSpecies) loadCoefficients(lanes, count, coefficients[p.species[j]]);
      loadLane(lanes, count, normal, reach - dist, vRel, list.history[k]);
      source[count] = LaneSource{k, i, j};
      if (++count == ContactLanes::kWidth) {
        flush(count);
        count = 0;
      }
    }
  }
  flush(count);
}

[[gnu::always_inline]] inline void addTo(ParticleStore& p, const ParticleAddition& a,
                                         bool rotation) {
  p.force.col(a.particle) += a.force;
  if (rotation) p.torque.col(a.particle) += a.torque;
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

// Thread t's rows. Every force and torque reaches a particle in a one-thread loop's order:
// a pair adds to j (> i) at once and to i through i's running sum, added after i's row. A
// particle of this thread that no earlier thread's row lists gets its additions at once;
// one that an earlier thread's row lists gets them after that thread's (`deferred`), and a
// particle of a later thread gets them from that thread (`outgoing`). So the bits are those
// of one thread, for any count.
template <class Model>
void pairForcesOf(StepContext& c, int t, LaneKernel kernel) {
  ParticleStore& p = c.particles;
  NeighborList& list = c.neighbors;
  ContactScratch& s = c.team[t];
  const Range rows{c.bounds[t], c.bounds[t + 1]};
  const bool alone = c.team.size() == 1;
  s.outgoing.clear();
  s.deferred.clear();
  DissipationSums* blocks = clearedBlocks(c, rows);
  WorstOverlap worst = alone ? c.worst : WorstOverlap{};
  double worstDelta = 0.0;
  const auto add = [&](const ParticleAddition& a) {
    if (alone) {
      addTo(p, a, Model::kRotation);
    } else if (a.particle >= rows.end) {
      s.outgoing.push_back(a);
    } else if (list.firstRow[a.particle] < rows.begin) {
      s.deferred.push_back(a);
    } else {
      addTo(p, a, Model::kRotation);
    }
  };
  RunningSum row;
  const auto commit = [&] {
    if (row.particle >= 0) add(ParticleAddition{row.particle, row.force, row.torque});
  };
  LaneSources source;
  gatherPairs<Model>(c, rows, s.lanes, source, [&](int count) {
    ContactLanes& lanes = s.lanes;
    kernel(lanes, count, c.dt, c.slipVelocity);
    for (int l = 0; l < count; ++l) {
      const auto [k, i, j] = source[l];
      list.history[k] = laneHistory(lanes, l);
      lanes.book<Model>(l, blocks[i / kLedgerBlock]);
      const double delta = lanes.delta[l];
      list.touching[k] = delta > 0.0;
      if (!(delta > 0.0)) continue;
      if (i != row.particle) {
        commit();
        row = RunningSum{i};
      }
      const Vec3 f = laneForce(lanes, l);
      const double ri = p.radius[i], rj = p.radius[j];
      Vec3 arm = Vec3::Zero();
      if constexpr (Model::kRotation) {
        arm = laneNormal(lanes, l).cross(laneTangential(lanes, l));  // eq. (11): r n x f_T
        row.torque += ri * arm;
      }
      row.force += f;
      add(ParticleAddition{j, -f, rj * arm});
      const double smaller = std::min(ri, rj);
      if (delta > worst.ratio * smaller) {  // a division only for a new worst contact
        worst = WorstOverlap{delta / smaller, i, j};
        worstDelta = delta;
      }
    }
  });
  commit();
  s.worst = worst;
  s.worstDelta = worstDelta;
  if (alone) c.worst = worst;
}

// After every thread's rows: the additions that waited for earlier threads.
void addDeferred(StepContext& c, int t, bool rotation) {
  ParticleStore& p = c.particles;
  const Range rows{c.bounds[t], c.bounds[t + 1]};
  for (int earlier = 0; earlier < t; ++earlier) {
    for (const ParticleAddition& a : c.team[earlier].outgoing) {
      if (a.particle >= rows.begin && a.particle < rows.end) addTo(p, a, rotation);
    }
  }
  for (const ParticleAddition& a : c.team[t].deferred) addTo(p, a, rotation);
}

template <class Model>
void pairForces(StepContext& c, LaneKernel kernel) {
  if (c.team.size() == 1) {
    pairForcesOf<Model>(c, 0, kernel);
  } else {
    onTeam(static_cast<int>(c.team.size()), [&](int t) {
      pairForcesOf<Model>(c, t, kernel);
#pragma omp barrier
      addDeferred(c, t, Model::kRotation);
    });
    const ParticleStore& p = c.particles;
    foldWorst(c, [&](const WorstOverlap& w) { return std::min(p.radius[w.i], p.radius[w.j]); });
  }
  bookBlocks<Model>(c);
}

// Particles [owned.begin, owned.end) against the walls: each thread evaluates its particles'
// wall contacts and adds their forces (a wall contact touches one particle); the overlap
// record and the walls' force on the cavity are folded after, in particle order.
template <class Model>
void wallForcesOf(StepContext& c, Range owned, LaneKernel kernel, ContactScratch& scratch) {
  ParticleStore& p = c.particles;
  WallContacts& walls = c.walls;
  ContactLanes& lanes = scratch.wallLanes;
  const bool oneSpecies = c.coefficients.speciesCount == 1;
  if (oneSpecies) fillCoefficients(lanes, c.coefficients.wall[0]);
  scratch.wallForceX.clear();
  DissipationSums* blocks = clearedBlocks(c, owned);
  WorstOverlap worst;
  double worstDelta = 0.0;
  unsigned touched = 0;
  const double extent[3] = {c.cavity.length, c.cavity.height, c.cavity.width};
  const double cavityX = c.primary.position;
  const Vec3 wallVelocity(c.primary.velocity, 0.0, 0.0);  // half step, like the particles'
  LaneSources source;
  int count = 0;
  RunningSum particle;
  const auto commit = [&] {
    if (particle.particle < 0) return;
    p.force.col(particle.particle) += particle.force;
    if constexpr (Model::kRotation) p.torque.col(particle.particle) += particle.torque;
    scratch.wallForceX.push_back(particle.force.x());
  };
  const auto scatter = [&] {
    kernel(lanes, count, c.dt, c.slipVelocity);
    for (int l = 0; l < count; ++l) {
      const auto [k, i, wall] = source[l];
      walls.history[k] = laneHistory(lanes, l);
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
      const double radius = p.radius[i];
      if (delta > worst.ratio * radius) {
        worst = WorstOverlap{delta / radius, i, -(wall + 1)};
        worstDelta = delta;
      }
      if (i != particle.particle) {
        commit();
        particle = RunningSum{i};
      }
      particle.force += laneForce(lanes, l);
      if constexpr (Model::kRotation) {
        particle.torque += radius * laneNormal(lanes, l).cross(laneTangential(lanes, l));
      }
    }
    count = 0;
  };
  for (int i = owned.begin; i < owned.end; ++i) {
    Vec3 at = p.position.col(i);
    at.x() -= cavityX;
    const double r = p.radius[i];
    // Most particles touch no wall: one test instead of six.
    if (walls.touching[i] == 0 && at.x() >= r && at.y() >= r && at.z() >= r &&
        at.x() <= extent[0] - r && at.y() <= extent[1] - r && at.z() <= extent[2] - r) {
      continue;
    }
    const Vec3 v = p.velocity.col(i) - wallVelocity;
    const Vec3 w = Model::kRotation ? Vec3(p.angularVelocity.col(i)) : Vec3::Zero();
    const PairCoefficients* coefficients =
        oneSpecies ? nullptr : &c.coefficients.wall[p.species[i]];
    for (int wall = 0; wall < 6; ++wall) {
      const int axis = wall / 2;
      const bool high = wall % 2 == 1;
      const double gap = high ? extent[axis] - at[axis] : at[axis];  // t in eq. (5)
      if (gap >= r && !(walls.touching[i] & (1u << wall))) continue;
      if (gap < 0.0) walls.outside[i] = 1;
      Vec3 normal = Vec3::Zero();
      normal[axis] = high ? 1.0 : -1.0;
      Vec3 vRel = v;
      if constexpr (Model::kRotation) vRel += w.cross(r * normal);
      // r - gap <= 0: the contact has just ended; the kernel releases its history.
      if (!oneSpecies) loadCoefficients(lanes, count, *coefficients);
      loadLane(lanes, count, normal, r - gap, vRel, walls.history[6 * i + wall]);
      source[count] = LaneSource{6 * i + wall, i, wall};
      if (++count == ContactLanes::kWidth) scatter();
    }
  }
  scatter();
  commit();
  scratch.worst = worst;
  scratch.worstDelta = worstDelta;
  scratch.wallsTouched = touched;
}

template <class Model>
void wallForces(StepContext& c, LaneKernel kernel) {
  onTeam(static_cast<int>(c.team.size()), [&](int t) {
    wallForcesOf<Model>(c, Range{c.bounds[t], c.bounds[t + 1]}, kernel, c.team[t]);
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

bool rotates(const AnyContactModel& model) {
  return std::visit([](auto m) { return decltype(m)::kRotation; }, model);
}

void addPairForces(const AnyContactModel& model, LaneKernel kernel, StepContext& context) {
  std::visit([&](auto m) { pairForces<decltype(m)>(context, kernel); }, model);
}

void addWallForces(const AnyContactModel& model, LaneKernel kernel, StepContext& context) {
  std::visit([&](auto m) { wallForces<decltype(m)>(context, kernel); }, model);
}

}  // namespace granudamp

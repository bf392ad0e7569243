#include "contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

template <class Model>
void pairForces(StepContext& c, LaneKernel kernel) {
  ParticleStore& p = c.particles;
  NeighborList& list = c.neighbors;
  ContactLanes& lanes = c.lanes;
  const int n = p.size();
  const int speciesCount = c.coefficients.speciesCount;
  Matrix3X& force = p.force;
  Matrix3X& torque = p.torque;
  const Matrix3X& position = p.position;
  const Matrix3X& velocity = p.velocity;
  const Matrix3X& spin = p.angularVelocity;
  WorstOverlap worst = c.worst;  // a local: the force writes cannot alias it
  LaneSources source;
  int count = 0;
  RunningSum row;
  const auto commit = [&] {
    if (row.particle < 0) return;
    force.col(row.particle) += row.force;
    if constexpr (Model::kRotation) torque.col(row.particle) += row.torque;
  };
  const auto scatter = [&] {
    kernel(lanes, count, c.dt, c.slipVelocity);
    for (int l = 0; l < count; ++l) {
      const auto [k, i, j] = source[l];
      lanes.book<Model>(l, c.ledger);
      list.history[k] = laneHistory(lanes, l);
      const double delta = lanes.delta[l];
      list.touching[k] = delta > 0.0;
      if (!(delta > 0.0)) continue;
      if (i != row.particle) {
        commit();
        row = RunningSum{i};
      }
      const Vec3 f = laneForce(lanes, l);
      row.force += f;
      force.col(j) -= f;
      const double ri = p.radius[i], rj = p.radius[j];
      if constexpr (Model::kRotation) {
        const Vec3 arm = laneNormal(lanes, l).cross(laneTangential(lanes, l));  // eq. (11): r n x f_T, same sign on both
        row.torque += ri * arm;
        torque.col(j) += rj * arm;
      }
      const double smaller = std::min(ri, rj);
      if (delta > worst.ratio * smaller) {  // a division only for a new worst contact
        worst = WorstOverlap{delta / smaller, i, j};
      }
    }
    count = 0;
  };
  for (int i = 0; i < n; ++i) {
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
      loadLane(lanes, count, normal, reach - dist, vRel, coefficients[p.species[j]], list.history[k]);
      source[count] = LaneSource{k, i, j};
      if (++count == ContactLanes::kWidth) scatter();
    }
  }
  scatter();
  commit();
  c.worst = worst;
}

template <class Model>
void wallForces(StepContext& c, LaneKernel kernel) {
  ParticleStore& p = c.particles;
  WallContacts& walls = c.walls;
  ContactLanes& lanes = c.lanes;
  const int n = p.size();
  const double extent[3] = {c.cavity.length, c.cavity.height, c.cavity.width};
  const double cavityX = c.primary.position;
  const Vec3 wallVelocity(c.primary.velocity, 0.0, 0.0);  // half step, like the particles'
  WorstOverlap worst = c.worst;
  double wallForceX = 0.0;
  LaneSources source;
  int count = 0;
  RunningSum particle;
  const auto commit = [&] {
    if (particle.particle < 0) return;
    p.force.col(particle.particle) += particle.force;
    if constexpr (Model::kRotation) p.torque.col(particle.particle) += particle.torque;
    wallForceX += particle.force.x();
  };
  const auto scatter = [&] {
    kernel(lanes, count, c.dt, c.slipVelocity);
    for (int l = 0; l < count; ++l) {
      const auto [k, i, wall] = source[l];
      lanes.book<Model>(l, c.ledger);
      walls.history[k] = laneHistory(lanes, l);
      const double delta = lanes.delta[l];
      const auto bit = static_cast<unsigned char>(1u << wall);
      unsigned char& touching = walls.touching[i];
      if (!(delta > 0.0)) {
        touching = static_cast<unsigned char>(touching & ~bit);
        continue;
      }
      touching |= bit;
      walls.touched |= bit;
      if (i != particle.particle) {
        commit();
        particle = RunningSum{i};
      }
      particle.force += laneForce(lanes, l);
      const double r = p.radius[i];
      if constexpr (Model::kRotation) {
        particle.torque += r * laneNormal(lanes, l).cross(laneTangential(lanes, l));
      }
      if (delta > worst.ratio * r) worst = WorstOverlap{delta / r, i, -(wall + 1)};
    }
    count = 0;
  };
  for (int i = 0; i < n; ++i) {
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
    const PairCoefficients& coefficients = c.coefficients.wall[p.species[i]];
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
      loadLane(lanes, count, normal, r - gap, vRel, coefficients, walls.history[6 * i + wall]);
      source[count] = LaneSource{6 * i + wall, i, wall};
      if (++count == ContactLanes::kWidth) scatter();
    }
  }
  scatter();
  commit();
  c.worst = worst;
  c.wallForceX = wallForceX;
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

void addPairForces(const AnyContactModel& model, StepContext& context) {
  const LaneKernel kernel = laneKernel(model);
  std::visit([&](auto m) { pairForces<decltype(m)>(context, kernel); }, model);
}

void addWallForces(const AnyContactModel& model, StepContext& context) {
  const LaneKernel kernel = laneKernel(model);
  std::visit([&](auto m) { wallForces<decltype(m)>(context, kernel); }, model);
}

}  // namespace granudamp

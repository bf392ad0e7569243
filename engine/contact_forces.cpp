#include "contact_forces.hpp"

#include <algorithm>
#include <cmath>

namespace granudamp {

namespace {

template <TangentialModel T, bool R>
AnyContactModel modelWith(bool damping) {
  return damping ? AnyContactModel{ContactModel<true, T, R>{}}
                 : AnyContactModel{ContactModel<false, T, R>{}};
}

template <class Model>
void pairForces(StepContext& c) {
  ParticleStore& p = c.particles;
  NeighborList& list = c.neighbors;
  const int n = p.size();
  const int speciesCount = c.coefficients.speciesCount;
  const double slip = c.slipVelocity;
  const double dt = c.dt;
  Matrix3X& force = p.force;
  Matrix3X& torque = p.torque;
  const Matrix3X& position = p.position;
  const Matrix3X& velocity = p.velocity;
  const Matrix3X& spin = p.angularVelocity;
  WorstOverlap worst = c.worst;  // a local: the force writes cannot alias it
  for (int i = 0; i < n; ++i) {
    const Vec3 pi = position.col(i);
    const Vec3 vi = velocity.col(i);
    const Vec3 wi = Model::kRotation ? Vec3(spin.col(i)) : Vec3::Zero();
    const double ri = p.radius[i];
    const PairCoefficients* row = &c.coefficients.pair[p.species[i] * speciesCount];
    Vec3 fi = Vec3::Zero();
    Vec3 ti = Vec3::Zero();
    for (int k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const int j = list.neighbors[k];
      const Vec3 d = position.col(j) - pi;
      const double rj = p.radius[j];
      const double reach = ri + rj;
      const double dist2 = d.squaredNorm();
      if (dist2 >= reach * reach && !list.touching[k]) continue;
      ContactHistory& h = list.history[k];
      const double dist = std::sqrt(dist2);
      const Vec3 normal = d / dist;
      Vec3 vRel = vi - velocity.col(j);
      if constexpr (Model::kRotation) {
        vRel += wi.cross(ri * normal) + Vec3(spin.col(j)).cross(rj * normal);
      }
      if (dist >= reach) {
        endContact<Model>(normal, vRel, dt, h, c.ledger);
        list.touching[k] = 0;
        continue;
      }
      list.touching[k] = 1;
      const double delta = reach - dist;
      const ContactForce cf = evaluateContact<Model>(row[p.species[j]], slip, normal, delta,
                                                     vRel, dt, h, c.ledger);
      fi += cf.force;
      force.col(j) -= cf.force;
      if constexpr (Model::kRotation) {
        const Vec3 arm = normal.cross(cf.tangential);  // eq. (11): r n x f_T, same sign on both
        ti += ri * arm;
        torque.col(j) += rj * arm;
      }
      const double smaller = std::min(ri, rj);
      if (delta > worst.ratio * smaller) {  // a division only for a new worst contact
        worst = WorstOverlap{delta / smaller, i, j};
      }
    }
    force.col(i) += fi;
    if constexpr (Model::kRotation) torque.col(i) += ti;
  }
  c.worst = worst;
}

template <class Model>
void wallForces(StepContext& c) {
  ParticleStore& p = c.particles;
  WallContacts& walls = c.walls;
  const int n = p.size();
  const double slip = c.slipVelocity;
  const double dt = c.dt;
  const double extent[3] = {c.cavity.length, c.cavity.height, c.cavity.width};
  const double cavityX = c.primary.position;
  const Vec3 wallVelocity(c.primary.velocity, 0.0, 0.0);  // half step, like the particles'
  WorstOverlap worst = c.worst;
  double wallForceX = 0.0;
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
    const PairCoefficients& coeff = c.coefficients.wall[p.species[i]];
    Vec3 f = Vec3::Zero();
    Vec3 tq = Vec3::Zero();
    unsigned char& touching = walls.touching[i];
    for (int wall = 0; wall < 6; ++wall) {
      const int axis = wall / 2;
      const bool high = wall % 2 == 1;
      const double gap = high ? extent[axis] - at[axis] : at[axis];  // t in eq. (5)
      const unsigned char bit = static_cast<unsigned char>(1u << wall);
      if (gap >= r && !(touching & bit)) continue;
      ContactHistory& h = walls.history[6 * i + wall];
      Vec3 normal = Vec3::Zero();
      normal[axis] = high ? 1.0 : -1.0;
      Vec3 vRel = v;
      if constexpr (Model::kRotation) vRel += w.cross(r * normal);
      if (gap >= r) {
        endContact<Model>(normal, vRel, dt, h, c.ledger);
        touching = static_cast<unsigned char>(touching & ~bit);
        continue;
      }
      touching |= bit;
      if (gap < 0.0) walls.outside[i] = 1;
      const double delta = r - gap;  // eq. (5)
      const ContactForce cf =
          evaluateContact<Model>(coeff, slip, normal, delta, vRel, dt, h, c.ledger);
      f += cf.force;
      if constexpr (Model::kRotation) tq += r * normal.cross(cf.tangential);
      if (delta > worst.ratio * r) worst = WorstOverlap{delta / r, i, -(wall + 1)};
    }
    p.force.col(i) += f;
    if constexpr (Model::kRotation) p.torque.col(i) += tq;
    wallForceX += f.x();
    walls.touched |= touching;
  }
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
  std::visit([&](auto m) { pairForces<decltype(m)>(context); }, model);
}

void addWallForces(const AnyContactModel& model, StepContext& context) {
  std::visit([&](auto m) { wallForces<decltype(m)>(context); }, model);
}

}  // namespace granudamp

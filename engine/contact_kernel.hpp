#pragma once
// The contact force law as a pure function of the contact geometry, templated on the model so
// the choice costs nothing inside the pair loop (HOOMD's evaluator pattern). Walls use the
// same function with the wall's coefficients (infinite mass and radius).
#include <cmath>

#include "contact_law.hpp"
#include "energy.hpp"
#include "types.hpp"

namespace granudamp {

// Per-contact state carried between steps (LAMMPS-style history).
struct ContactHistory {
  Vec3 spring = Vec3::Zero();           // m, tangential spring elongation xi
  Vec3 tangentialForce = Vec3::Zero();  // N, F_t on i at the previous step (work trapezoid)
  double springEnergy = 0.0;            // J, 1/2 k_t |xi|^2 at the previous step
  double dampingForce = 0.0;            // N, normal dissipative force at the previous step
};

// Compile-time model: which terms a scene uses (specialized at setup, no per-contact branch).
// Rotation needs a tangential force to drive it; without rotation the tangential force still
// acts on the centres (a cheaper, rougher model, for the speed-against-error ladder).
template <bool Damping, TangentialModel Tangential, bool Rotation = Tangential != TangentialModel::None>
struct ContactModel {
  static_assert(!Rotation || Tangential != TangentialModel::None, "rotation needs friction");
  static constexpr bool kDamping = Damping;
  static constexpr TangentialModel kTangential = Tangential;
  static constexpr bool kRotation = Rotation;
};

struct ContactForce {
  Vec3 force;       // N, on i (the opposite acts on j or the wall)
  Vec3 tangential;  // N, tangential part of force (torque r n x f_T, eq. (11))
};

// n: unit vector from i to j (or to the wall); delta > 0: overlap, eqs. (4), (5);
// vRel: velocity of i's contact point relative to j's (half-step velocities); dt: step.
// Always inlined: as a call it returned 48 bytes through memory and kept the pair loop from
// holding its values in registers (a third of a step's time sat in the call itself).
template <class Model>
[[gnu::always_inline]] inline ContactForce evaluateContact(const PairCoefficients& c, double slipVelocity,
                                    const Vec3& n, double delta, const Vec3& vRel, double dt,
                                    ContactHistory& h, EnergyLedger& ledger) {
  const double rootDelta = std::sqrt(delta);
  const double deltaDot = vRel.dot(n);           // > 0 while approaching
  const double elastic = c.kn * delta * rootDelta;  // eq. (3), Hertz spring
  double normal = elastic;
  [[maybe_unused]] double quarterDelta = 0.0;
  if constexpr (Model::kDamping) {
    quarterDelta = std::sqrt(rootDelta);
    double damping = c.dampN * quarterDelta * deltaDot;  // eq. (8), Tsuji et al. 1992
    if (elastic + damping < 0.0) damping = -elastic;   // no adhesion: clip the total at zero
    ledger.normalDamping += 0.5 * (h.dampingForce + damping) * deltaDot * dt;
    h.dampingForce = damping;
    normal = elastic + damping;
  }
  ContactForce out{-normal * n, Vec3::Zero()};
  if constexpr (Model::kTangential == TangentialModel::Mindlin) {
    const Vec3 vt = vRel - deltaDot * n;
    // Carry the spring into the current tangent plane, keeping its length (LAMMPS): one
    // square root of the squared-length ratio instead of two norms.
    Vec3 xi = h.spring;
    const double length2 = xi.squaredNorm();
    xi -= xi.dot(n) * n;
    const double projected2 = xi.squaredNorm();
    if (projected2 > 0.0) xi *= std::sqrt(length2 / projected2);
    xi += vt * dt;
    const double kt = c.kt * rootDelta;  // Mindlin no-slip stiffness 8 G* sqrt(R* delta)
    Vec3 ft = -kt * xi;
    if constexpr (Model::kDamping) ft -= (c.dampT * quarterDelta) * vt;
    const double cap = c.mu * normal;
    const double ft2 = ft.squaredNorm();
    if (ft2 > cap * cap) {  // slip: Coulomb force; the spring is reset to hold the limit
      ft *= cap / std::sqrt(ft2);
      xi = -ft / kt;
      // LAMMPS's rule (slipDashpot = 1): spring and dashpot together hold the limit.
      if constexpr (Model::kDamping) xi -= (c.slipDashpot * c.dampT * quarterDelta / kt) * vt;
    }
    const double springEnergy = 0.5 * kt * xi.squaredNorm();
    // Tangential work on the pair not stored in the spring is dissipated (slip, dashpot,
    // and the history spring's stiffness change).
    ledger.friction += -0.5 * (h.tangentialForce + ft).dot(vRel) * dt -
                       (springEnergy - h.springEnergy);
    h.spring = xi;
    h.springEnergy = springEnergy;
    h.tangentialForce = ft;
    out.tangential = ft;
  } else if constexpr (Model::kTangential == TangentialModel::Sliding) {
    // Eq. (9), -mu F_N vt/|vt|, made linear below slipVelocity so it is defined at zero slip.
    const Vec3 vt = vRel - deltaDot * n;
    const Vec3 ft = (-c.mu * normal / std::max(vt.norm(), slipVelocity)) * vt;
    ledger.friction += -0.5 * (h.tangentialForce + ft).dot(vRel) * dt;
    h.tangentialForce = ft;
    out.tangential = ft;
  }
  out.force += out.tangential;
  return out;
}

// A contact that was touching at the previous step and is not now (the caller keeps the
// touching flags apart from the history, so the loop reads history only for real contacts): book the last half of the
// trapezoids (the force falls to zero) and release the spring energy as dissipation.
template <class Model>
inline void endContact(const Vec3& n, const Vec3& vRel, double dt, ContactHistory& h,
                       EnergyLedger& ledger) {
  if constexpr (Model::kDamping) {
    ledger.normalDamping += 0.5 * h.dampingForce * vRel.dot(n) * dt;
  }
  if constexpr (Model::kTangential != TangentialModel::None) {
    ledger.friction += -0.5 * h.tangentialForce.dot(vRel) * dt + h.springEnergy;
  }
  h = ContactHistory{};
}

// Elastic energy of a contact at overlap delta with the stored spring (for EnergyState).
inline double normalElasticEnergy(const PairCoefficients& c, double delta) {
  return 0.4 * c.kn * delta * delta * std::sqrt(delta);
}

}  // namespace granudamp

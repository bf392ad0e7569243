#pragma once
// One contact through the lanes' kernel: the contact law as a function of one contact's
// geometry, for tests and probes (the stages run whole batches, contact_forces.cpp), and
// the contact history with the lanes' gather and scatter.
#include <cmath>

#include "contact_lanes.hpp"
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

// Lane l of `lanes` gets a contact's coefficients.
inline void loadCoefficients(ContactLanes& lanes, int l, const PairCoefficients& c) {
  lanes.kn[l] = c.kn;
  lanes.dampN[l] = c.dampN;
  lanes.kt[l] = c.kt;
  lanes.dampT[l] = c.dampT;
  lanes.mu[l] = c.mu;
  lanes.slipDashpot[l] = c.slipDashpot;
}

// Lane l of `lanes` gets one contact's geometry and history (its coefficients apart).
inline void loadLane(ContactLanes& lanes, int l, const Vec3& normal, double overlap,
                     const Vec3& relativeVelocity, const ContactHistory& h) {
  lanes.nx[l] = normal.x();
  lanes.ny[l] = normal.y();
  lanes.nz[l] = normal.z();
  lanes.delta[l] = overlap;
  lanes.vx[l] = relativeVelocity.x();
  lanes.vy[l] = relativeVelocity.y();
  lanes.vz[l] = relativeVelocity.z();
  lanes.springX[l] = h.spring.x();
  lanes.springY[l] = h.spring.y();
  lanes.springZ[l] = h.spring.z();
  lanes.tangentialX[l] = h.tangentialForce.x();
  lanes.tangentialY[l] = h.tangentialForce.y();
  lanes.tangentialZ[l] = h.tangentialForce.z();
  lanes.springEnergy[l] = h.springEnergy;
  lanes.dampingForce[l] = h.dampingForce;
}

// Lane l gets one contact: its geometry, coefficients and history.
inline void loadLane(ContactLanes& lanes, int l, const Vec3& normal, double overlap,
                     const Vec3& relativeVelocity, const PairCoefficients& c,
                     const ContactHistory& h) {
  loadCoefficients(lanes, l, c);
  loadLane(lanes, l, normal, overlap, relativeVelocity, h);
}

// After the kernel: lane l's history, its force on i, and the force's tangential part.
inline ContactHistory laneHistory(const ContactLanes& b, int l) {
  return ContactHistory{Vec3(b.springX[l], b.springY[l], b.springZ[l]),
                        Vec3(b.tangentialX[l], b.tangentialY[l], b.tangentialZ[l]),
                        b.springEnergy[l], b.dampingForce[l]};
}
inline Vec3 laneForce(const ContactLanes& b, int l) {
  return Vec3(b.forceX[l], b.forceY[l], b.forceZ[l]);
}
inline Vec3 laneTangential(const ContactLanes& b, int l) {
  return Vec3(b.tangentialX[l], b.tangentialY[l], b.tangentialZ[l]);
}
inline Vec3 laneNormal(const ContactLanes& b, int l) { return Vec3(b.nx[l], b.ny[l], b.nz[l]); }

struct ContactForce {
  Vec3 force;       // N, on i (the opposite acts on j or the wall)
  Vec3 tangential;  // N, tangential part of force (torque r n x f_T, eq. (11))
};

// n: unit vector from i to j (or to the wall); delta > 0: overlap, eqs. (4), (5), <= 0: the
// contact has ended (its history is released); vRel: velocity of i's contact point relative
// to j's (half-step velocities); dt: step.
template <class Model>
ContactForce evaluateContact(const PairCoefficients& c, double slipVelocity, const Vec3& n,
                             double delta, const Vec3& vRel, double dt, ContactHistory& h,
                             EnergyLedger& ledger) {
  ContactLanes lanes;
  loadLane(lanes, 0, n, delta, vRel, c, h);
  laneKernel(AnyContactModel{Model{}})(lanes, 1, dt, slipVelocity);
  lanes.book<Model>(0, ledger);
  h = laneHistory(lanes, 0);
  return ContactForce{laneForce(lanes, 0), laneTangential(lanes, 0)};
}

// Elastic energy of a contact at overlap delta with the stored spring (for EnergyState).
inline double normalElasticEnergy(const PairCoefficients& c, double delta) {
  return 0.4 * c.kn * delta * delta * std::sqrt(delta);
}

}  // namespace granudamp

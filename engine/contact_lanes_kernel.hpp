#pragma once
// The contact law on lanes. Included only by the kernel's translation units, each compiled
// for one instruction set and naming its own namespace (GRANUDAMP_LANE_ISA), so that the
// instantiations of the two never meet. Branches are selects: every lane computes both sides
// of a choice. So that no lane divides by zero or takes the root of a negative number (the
// tests trap those), a guarded operand is safe on both sides of its select (x + (c ? 0 : 1)
// with x > 0 where c holds, or max(x, 0) as 0.5 (x + |x|)): the compiler may move a select
// past the operation it guards (it did: sqrt(c ? x : 0) became c ? sqrt(x) : 0). The chosen
// side's arithmetic is exactly that of a contact-by-contact evaluation. Nothing here may be an
// out-of-line inline function outside this namespace (no std::max, no Eigen): the linker
// could keep this instruction set's copy for every caller.
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "contact_lanes.hpp"

#ifndef GRANUDAMP_LANE_ISA
#error "define GRANUDAMP_LANE_ISA before including contact_lanes_kernel.hpp"
#endif

namespace granudamp::GRANUDAMP_LANE_ISA {

// The law in stages (normal force, Mindlin's spring, tangential force and work), each a
// function forced inline into the one `omp simd` loop: a call the vectorizer met would keep
// the loop scalar. The stages' statements are the single loop body's, in its order, so the
// arithmetic (every bit) and the vectorization are unchanged; the loop itself still reads the
// lane's inputs, since a stage that returned them moved the compiler's register choices. Each
// stage reads and writes lane l's columns itself and hands on only what the next one uses.

// Real: the arithmetic's type. double is the reference; float (ForcePrecision::Single) reads
// the lanes' doubles, computes in single precision on twice as many lanes a vector, and
// writes doubles back (positions, velocities and the sums stay double).
template <class Real>
struct LaneContact {
  Real nx, ny, nz, vx, vy, vz;
  Real delta, rootDelta, deltaDot;
  bool live;  // otherwise the contact ended this step
  // What a live contact stores, 0 for an ended one. In single precision as a product, so
  // that every lane's conversions are used whatever the lane: the compiler would move a
  // conversion (which may trap) under the condition, and that keeps the loop scalar.
  double liveScale;
  [[gnu::always_inline]] double keep(Real x) const {
    if constexpr (std::is_same_v<Real, double>) {
      return live ? x : 0.0;
    } else {
      return static_cast<double>(x) * liveScale;
    }
  }
};

// The normal force (eqs. (3), (8)); with damping, the dashpot's force and work are stored and
// quarterDelta is delta^(1/4).
template <class Model, class Real>
[[gnu::always_inline]] inline Real normalForce(ContactLanes& b, int l, const LaneContact<Real>& c,
                                               Real h, Real& quarterDelta) {
  constexpr Real half = 0.5f, zero = 0.0f;
  const Real elastic = static_cast<Real>(b.kn[l]) * c.delta * c.rootDelta;  // eq. (3), Hertz
  if constexpr (!Model::kDamping) {
    return elastic;
  } else {
    quarterDelta = std::sqrt(c.rootDelta);
    const Real viscous = static_cast<Real>(b.dampN[l]) * quarterDelta * c.deltaDot;  // eq. (8)
    // No adhesion: the total is clipped at zero.
    const Real damping = elastic + viscous < zero ? -elastic : viscous;
    const Real before = static_cast<Real>(b.dampingForce[l]);
    // Trapezoid over the step; an ended contact's force falls to zero.
    const Real dampingWork = c.live ? half * (before + damping) * c.deltaDot * h
                                    : half * before * c.deltaDot * h;
    b.dampingWork[l] = dampingWork;
    b.dampingForce[l] = c.keep(damping);
    return elastic + damping;
  }
}

// Carries the history spring into the current tangent plane, keeping its length (LAMMPS):
// one square root of the squared-length ratio instead of two norms; then stretches it by the
// step's tangential motion.
template <class Real>
[[gnu::always_inline]] inline void carrySpring(const ContactLanes& b, int l,
                                               const LaneContact<Real>& c, Real vtx, Real vty,
                                               Real vtz, Real h, Real& sx, Real& sy, Real& sz) {
  constexpr Real zero = 0.0f, one = 1.0f;
  sx = static_cast<Real>(b.springX[l]);
  sy = static_cast<Real>(b.springY[l]);
  sz = static_cast<Real>(b.springZ[l]);
  const Real length2 = sx * sx + sy * sy + sz * sz;
  const Real along = sx * c.nx + sy * c.ny + sz * c.nz;
  sx -= along * c.nx;
  sy -= along * c.ny;
  sz -= along * c.nz;
  const Real projected2 = sx * sx + sy * sy + sz * sz;
  const bool turns = projected2 > zero;
  const Real ratio = std::sqrt(length2 / (projected2 + (turns ? zero : one)));
  const Real stretch = turns ? ratio : one;
  sx = sx * stretch + vtx * h;
  sy = sy * stretch + vty * h;
  sz = sz * stretch + vtz * h;
}

// The Mindlin spring's force t, capped at Coulomb's limit (the spring then reset to hold it);
// stores the spring and returns its energy.
template <class Model, class Real>
[[gnu::always_inline]] inline Real mindlinForce(ContactLanes& b, int l, const LaneContact<Real>& c,
                                                Real vtx, Real vty, Real vtz, Real h, Real normal,
                                                Real quarterDelta, Real& tx, Real& ty, Real& tz) {
  constexpr Real half = 0.5f, zero = 0.0f, one = 1.0f;
  Real sx, sy, sz;
  carrySpring(b, l, c, vtx, vty, vtz, h, sx, sy, sz);
  // Mindlin no-slip stiffness 8 G* sqrt(R* delta)
  const Real kt = static_cast<Real>(b.kt[l]) * c.rootDelta;
  tx = -kt * sx;
  ty = -kt * sy;
  tz = -kt * sz;
  [[maybe_unused]] Real eta = zero;
  if constexpr (Model::kDamping) {
    eta = static_cast<Real>(b.dampT[l]) * quarterDelta;
    tx -= eta * vtx;
    ty -= eta * vty;
    tz -= eta * vtz;
  }
  const Real cap = static_cast<Real>(b.mu[l]) * normal;
  const Real ft2 = tx * tx + ty * ty + tz * tz;
  // Slip: the Coulomb force; the spring is reset to hold the limit.
  const bool slips = c.live & (ft2 > cap * cap);
  const Real scale = cap / std::sqrt(ft2 + (slips ? zero : one));
  const Real ktSafe = kt + (slips ? zero : one);
  tx = slips ? tx * scale : tx;
  ty = slips ? ty * scale : ty;
  tz = slips ? tz * scale : tz;
  Real rx = -tx / ktSafe, ry = -ty / ktSafe, rz = -tz / ktSafe;
  if constexpr (Model::kDamping) {
    // LAMMPS's rule (slipDashpot = 1): spring and dashpot together hold the limit.
    // (A test, not a product with slipDashpot: only the slip side uses it, and a
    // conversion there would keep the single-precision loop scalar.)
    const bool lessDashpot = b.slipDashpot[l] != 0.0;
    const Real reset = lessDashpot ? eta / ktSafe : zero;
    rx -= reset * vtx;
    ry -= reset * vty;
    rz -= reset * vtz;
  }
  sx = slips ? rx : sx;
  sy = slips ? ry : sy;
  sz = slips ? rz : sz;
  const Real springEnergy = half * kt * (sx * sx + sy * sy + sz * sz);
  b.springX[l] = c.keep(sx);
  b.springY[l] = c.keep(sy);
  b.springZ[l] = c.keep(sz);
  return springEnergy;
}

// The tangential force t (Mindlin's spring or the regularized sliding law), its stored
// history and the friction's work.
template <class Model, class Real>
[[gnu::always_inline]] inline void tangentialForce(ContactLanes& b, int l,
                                                   const LaneContact<Real>& c, Real h, Real slip,
                                                   Real normal, Real quarterDelta, Real& tx,
                                                   Real& ty, Real& tz) {
  constexpr Real half = 0.5f, zero = 0.0f;
  const Real tx0 = static_cast<Real>(b.tangentialX[l]), ty0 = static_cast<Real>(b.tangentialY[l]),
             tz0 = static_cast<Real>(b.tangentialZ[l]);
  const Real vtx = c.vx - c.deltaDot * c.nx, vty = c.vy - c.deltaDot * c.ny,
             vtz = c.vz - c.deltaDot * c.nz;
  Real springEnergy = zero;
  if constexpr (Model::kTangential == TangentialModel::Mindlin) {
    springEnergy = mindlinForce<Model>(b, l, c, vtx, vty, vtz, h, normal, quarterDelta, tx, ty, tz);
  } else {
    // Eq. (9), -mu F_N vt/|vt|, made linear below slip so it is defined at zero slip.
    const Real speed = std::sqrt(vtx * vtx + vty * vty + vtz * vtz);
    const Real factor = -static_cast<Real>(b.mu[l]) * normal / (speed < slip ? slip : speed);
    tx = factor * vtx;
    ty = factor * vty;
    tz = factor * vtz;
  }
  // Tangential work on the pair not stored in the spring is dissipated (slip, dashpot,
  // and the history spring's stiffness change); an ended contact releases its spring.
  const Real storedBefore = static_cast<Real>(b.springEnergy[l]);
  const Real work = c.live ? (tx0 + tx) * c.vx + (ty0 + ty) * c.vy + (tz0 + tz) * c.vz
                           : tx0 * c.vx + ty0 * c.vy + tz0 * c.vz;
  const Real frictionWork = c.live ? -half * work * h - (springEnergy - storedBefore)
                                   : -half * work * h + storedBefore;
  b.frictionWork[l] = frictionWork;
  b.springEnergy[l] = c.keep(springEnergy);
  b.tangentialX[l] = c.keep(tx);
  b.tangentialY[l] = c.keep(ty);
  b.tangentialZ[l] = c.keep(tz);
}

template <class Model, class Real>
void evaluateLanes(ContactLanes& b, int count, double dt, double slipVelocity) {
  [[maybe_unused]] const Real slip = static_cast<Real>(slipVelocity);
  const Real h = static_cast<Real>(dt);
  const Real half = 0.5f, zero = 0.0f;
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const Real nx = static_cast<Real>(b.nx[l]), ny = static_cast<Real>(b.ny[l]),
               nz = static_cast<Real>(b.nz[l]);
    const Real vx = static_cast<Real>(b.vx[l]), vy = static_cast<Real>(b.vy[l]),
               vz = static_cast<Real>(b.vz[l]);
    const Real overlap = static_cast<Real>(b.delta[l]);
    const bool live = overlap > zero;  // otherwise the contact ended this step
    const double liveScale = live ? 1.0 : 0.0;
    const Real delta = half * (overlap + std::fabs(overlap));  // max(delta, 0), exactly
    const Real rootDelta = std::sqrt(delta);
    const Real deltaDot = vx * nx + vy * ny + vz * nz;  // > 0 while approaching
    const LaneContact<Real> c{nx, ny, nz, vx, vy, vz, delta, rootDelta, deltaDot, live, liveScale};
    [[maybe_unused]] Real quarterDelta = zero;
    const Real normal = normalForce<Model>(b, l, c, h, quarterDelta);
    Real fx = -normal * c.nx, fy = -normal * c.ny, fz = -normal * c.nz;
    if constexpr (Model::kTangential != TangentialModel::None) {
      Real tx, ty, tz;
      tangentialForce<Model>(b, l, c, h, slip, normal, quarterDelta, tx, ty, tz);
      fx += tx;
      fy += ty;
      fz += tz;
    }
    b.forceX[l] = c.keep(fx);
    b.forceY[l] = c.keep(fy);
    b.forceZ[l] = c.keep(fz);
  }
}

// One kernel a model, in AnyContactModel's order, a table a precision.
template <class Real, std::size_t... I>
constexpr lane_isa::KernelTable kernelTable(std::index_sequence<I...>) {
  return {&evaluateLanes<std::variant_alternative_t<I, AnyContactModel>, Real>...};
}
inline constexpr lane_isa::KernelTables kKernels = {
    kernelTable<double>(std::make_index_sequence<std::variant_size_v<AnyContactModel>>{}),
    kernelTable<float>(std::make_index_sequence<std::variant_size_v<AnyContactModel>>{})};

}  // namespace granudamp::GRANUDAMP_LANE_ISA

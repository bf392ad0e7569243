#pragma once
// The contact law on lanes. Included only by the kernel's translation units, each compiled
// for one instruction set and naming its own namespace (GRANUDAMP_LANE_ISA), so that the
// instantiations of the two never meet. Branches are selects: every lane computes both sides
// of a choice. So that no lane divides by zero or takes the root of a negative number (the
// tests trap those), a guarded operand is safe on both sides of its select (x + (c ? 0 : 1)
// with x > 0 where c holds, or max(x, 0) as 0.5 (x + |x|)): the compiler may move a select
// past the operation it guards (it did: sqrt(c ? x : 0) became c ? sqrt(x) : 0). The chosen
// side's arithmetic is exactly that of a contact-by-contact evaluation. Nothing here may be an out-of-line inline function (no
// std::max, no Eigen): the linker could keep this instruction set's copy for every caller.
#include <cmath>
#include <cstddef>
#include <utility>

#include "contact_lanes.hpp"

#ifndef GRANUDAMP_LANE_ISA
#error "define GRANUDAMP_LANE_ISA before including contact_lanes_kernel.hpp"
#endif

namespace granudamp::GRANUDAMP_LANE_ISA {

template <class Model>
void evaluateLanes(ContactLanes& b, int count, double dt, double slipVelocity) {
  [[maybe_unused]] const double slip = slipVelocity;
#pragma omp simd
  for (int l = 0; l < count; ++l) {
    const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
    const double vx = b.vx[l], vy = b.vy[l], vz = b.vz[l];
    const bool live = b.delta[l] > 0.0;  // otherwise the contact ended this step
    const double delta = 0.5 * (b.delta[l] + std::fabs(b.delta[l]));  // max(delta, 0), exactly
    const double rootDelta = std::sqrt(delta);
    const double deltaDot = vx * nx + vy * ny + vz * nz;  // > 0 while approaching
    const double elastic = b.kn[l] * delta * rootDelta;  // eq. (3), Hertz spring
    double normal = elastic;
    [[maybe_unused]] double quarterDelta = 0.0;
    if constexpr (Model::kDamping) {
      quarterDelta = std::sqrt(rootDelta);
      const double viscous = b.dampN[l] * quarterDelta * deltaDot;  // eq. (8), Tsuji et al.
      // No adhesion: the total is clipped at zero.
      const double damping = elastic + viscous < 0.0 ? -elastic : viscous;
      // Trapezoid over the step; an ended contact's force falls to zero.
      b.dampingWork[l] = live ? 0.5 * (b.dampingForce[l] + damping) * deltaDot * dt
                              : 0.5 * b.dampingForce[l] * deltaDot * dt;
      b.dampingForce[l] = live ? damping : 0.0;
      normal = elastic + damping;
    }
    double fx = -normal * nx, fy = -normal * ny, fz = -normal * nz;
    if constexpr (Model::kTangential != TangentialModel::None) {
      const double tx0 = b.tangentialX[l], ty0 = b.tangentialY[l], tz0 = b.tangentialZ[l];
      const double vtx = vx - deltaDot * nx, vty = vy - deltaDot * ny, vtz = vz - deltaDot * nz;
      double tx, ty, tz;
      double springEnergy = 0.0;
      if constexpr (Model::kTangential == TangentialModel::Mindlin) {
        // Carry the spring into the current tangent plane, keeping its length (LAMMPS): one
        // square root of the squared-length ratio instead of two norms.
        double sx = b.springX[l], sy = b.springY[l], sz = b.springZ[l];
        const double length2 = sx * sx + sy * sy + sz * sz;
        const double along = sx * nx + sy * ny + sz * nz;
        sx -= along * nx;
        sy -= along * ny;
        sz -= along * nz;
        const double projected2 = sx * sx + sy * sy + sz * sz;
        const bool turns = projected2 > 0.0;
        const double ratio = std::sqrt(length2 / (projected2 + (turns ? 0.0 : 1.0)));
        const double stretch = turns ? ratio : 1.0;
        sx = sx * stretch + vtx * dt;
        sy = sy * stretch + vty * dt;
        sz = sz * stretch + vtz * dt;
        const double kt = b.kt[l] * rootDelta;  // Mindlin no-slip stiffness 8 G* sqrt(R* delta)
        tx = -kt * sx;
        ty = -kt * sy;
        tz = -kt * sz;
        [[maybe_unused]] double eta = 0.0;
        if constexpr (Model::kDamping) {
          eta = b.dampT[l] * quarterDelta;
          tx -= eta * vtx;
          ty -= eta * vty;
          tz -= eta * vtz;
        }
        const double cap = b.mu[l] * normal;
        const double ft2 = tx * tx + ty * ty + tz * tz;
        // Slip: the Coulomb force; the spring is reset to hold the limit.
        const bool slips = live & (ft2 > cap * cap);
        const double scale = cap / std::sqrt(ft2 + (slips ? 0.0 : 1.0));
        const double ktSafe = kt + (slips ? 0.0 : 1.0);
        tx = slips ? tx * scale : tx;
        ty = slips ? ty * scale : ty;
        tz = slips ? tz * scale : tz;
        double rx = -tx / ktSafe, ry = -ty / ktSafe, rz = -tz / ktSafe;
        if constexpr (Model::kDamping) {
          // LAMMPS's rule (slipDashpot = 1): spring and dashpot together hold the limit.
          const double reset = b.slipDashpot[l] * b.dampT[l] * quarterDelta / ktSafe;
          rx -= reset * vtx;
          ry -= reset * vty;
          rz -= reset * vtz;
        }
        sx = slips ? rx : sx;
        sy = slips ? ry : sy;
        sz = slips ? rz : sz;
        springEnergy = 0.5 * kt * (sx * sx + sy * sy + sz * sz);
        b.springX[l] = live ? sx : 0.0;
        b.springY[l] = live ? sy : 0.0;
        b.springZ[l] = live ? sz : 0.0;
      } else {
        // Eq. (9), -mu F_N vt/|vt|, made linear below slip so it is defined at zero slip.
        const double speed = std::sqrt(vtx * vtx + vty * vty + vtz * vtz);
        const double factor = -b.mu[l] * normal / (speed < slip ? slip : speed);
        tx = factor * vtx;
        ty = factor * vty;
        tz = factor * vtz;
      }
      // Tangential work on the pair not stored in the spring is dissipated (slip, dashpot,
      // and the history spring's stiffness change); an ended contact releases its spring.
      const double work = live ? (tx0 + tx) * vx + (ty0 + ty) * vy + (tz0 + tz) * vz
                               : tx0 * vx + ty0 * vy + tz0 * vz;
      b.frictionWork[l] = live ? -0.5 * work * dt - (springEnergy - b.springEnergy[l])
                               : -0.5 * work * dt + b.springEnergy[l];
      b.springEnergy[l] = live ? springEnergy : 0.0;
      b.tangentialX[l] = live ? tx : 0.0;
      b.tangentialY[l] = live ? ty : 0.0;
      b.tangentialZ[l] = live ? tz : 0.0;
      fx += tx;
      fy += ty;
      fz += tz;
    }
    b.forceX[l] = live ? fx : 0.0;
    b.forceY[l] = live ? fy : 0.0;
    b.forceZ[l] = live ? fz : 0.0;
  }
}

// One kernel a model, in AnyContactModel's order.
template <std::size_t... I>
constexpr std::array<LaneKernel, sizeof...(I)> kernelTable(std::index_sequence<I...>) {
  return {&evaluateLanes<std::variant_alternative_t<I, AnyContactModel>>...};
}
inline constexpr auto kKernels =
    kernelTable(std::make_index_sequence<std::variant_size_v<AnyContactModel>>{});

}  // namespace granudamp::GRANUDAMP_LANE_ISA

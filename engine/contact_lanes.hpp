#pragma once
// Contacts in lanes: a batch of contacts as a structure of arrays, so that the contact law
// runs on the vector units (one contact a lane). The stages gather a batch's geometry and
// history into the lanes, run the law over the batch, and scatter the forces back in contact
// order, so that every sum is taken in the same order as a contact-by-contact loop.
// No Eigen here: the kernel's translation units, compiled for other instruction sets, include
// only this (an inline function they emitted could replace the portable one at link time).
#include <array>

#include "contact_model.hpp"
#include "energy.hpp"

namespace granudamp {

struct ContactLanes {
  // 64 lanes of 28 doubles, 14 KiB: in the L1 cache between the gather and the scatter.
  // Plain arrays: no inline accessor that each instruction set's unit would emit.
  static constexpr int kWidth = 64;

  // In. n: unit normal from i to j (or to the wall); delta: overlap, <= 0 for a contact that
  // has just ended; v: velocity of i's contact point relative to j's (half step).
  alignas(64) double nx[kWidth], ny[kWidth], nz[kWidth], delta[kWidth], vx[kWidth], vy[kWidth],
      vz[kWidth];
  // In: the pair's coefficients (PairCoefficients).
  alignas(64) double kn[kWidth], dampN[kWidth], kt[kWidth], dampT[kWidth], mu[kWidth],
      slipDashpot[kWidth];
  // In and out: the contact's history (ContactHistory), zero after a contact ends.
  alignas(64) double springX[kWidth], springY[kWidth], springZ[kWidth], tangentialX[kWidth],
      tangentialY[kWidth], tangentialZ[kWidth], springEnergy[kWidth], dampingForce[kWidth];
  // Out: the force on i (the opposite acts on j), its tangential part (for the torque), and
  // the energy the step dissipated in the normal dashpot and tangentially (trapezoids).
  alignas(64) double forceX[kWidth], forceY[kWidth], forceZ[kWidth], dampingWork[kWidth],
      frictionWork[kWidth];

  // Adds lane l's dissipation to `sums` (an EnergyLedger or a DissipationSums).
  template <class Model, class Sums>
  void book(int l, Sums& sums) const;
};

// Dissipation (J) summed over some contacts: one block of particles' contacts of a step.
struct DissipationSums {
  double normalDamping = 0.0, friction = 0.0;
};

// The contact stages sum their dissipation by blocks of this many particles (each block's
// contacts in contact order), and the ledger adds the blocks' sums in block order: the same
// sums for any thread count (a thread's particles are whole blocks), without a serial pass
// over every contact.
inline constexpr int kLedgerBlock = 64;

// Adds one contact's dissipation to `sums` (an EnergyLedger or a DissipationSums): only the
// terms the model has (the others were never computed).
template <class Model, class Sums>
void bookDissipation(Sums& sums, double dampingWork, double frictionWork) {
  if constexpr (Model::kDamping) sums.normalDamping += dampingWork;
  if constexpr (Model::kTangential != TangentialModel::None) sums.friction += frictionWork;
}

template <class Model, class Sums>
void ContactLanes::book(int l, Sums& sums) const {
  bookDissipation<Model>(sums, dampingWork[l], frictionWork[l]);
}

// The contact law over lanes [0, count): dt is the step (0: present forces, no work booked),
// slipVelocity the sliding model's regularization (ContactSettings::slipVelocity).
using LaneKernel = void (*)(ContactLanes& lanes, int count, double dt, double slipVelocity);

// The kernel of `model` for this machine's vector units. Every build has the portable kernel
// (any x86-64, or any other target); an x86-64 build also has an AVX-512 one, chosen at run
// time when the processor has it, unless GRANUDAMP_ISA=portable. Both give the same bits:
// no contraction into fused multiply-adds, and IEEE square roots and divisions in either.
LaneKernel laneKernel(const AnyContactModel& model,
                      ForcePrecision precision = ForcePrecision::Double);
// "avx512" or "portable": the kernel laneKernel returns.
const char* laneIsa();

}  // namespace granudamp

namespace granudamp::lane_isa {
// The kernels of each model (AnyContactModel's order), a table a precision (ForcePrecision's
// order), one pair of tables an instruction set.
using KernelTable = std::array<LaneKernel, std::variant_size_v<AnyContactModel>>;
using KernelTables = std::array<KernelTable, 2>;
const KernelTables& portable();
const KernelTables& avx512();  // only in builds with GRANUDAMP_HAVE_AVX512
}  // namespace granudamp::lane_isa

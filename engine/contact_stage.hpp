#pragma once
// The contact stages' data as the vector units see it: raw columns of the particles and of the
// contacts, which persist from one neighbour rebuild to the next, so that a step gathers only
// positions, velocities and spins (and each contact's 64-byte history, in place) and writes
// each contact's force where the particles' sums read it. No Eigen and no inline function
// that a unit compiled for another instruction set could emit (contact_lanes.hpp says why).
#include <array>
#include <variant>

#include "contact_lanes.hpp"
#include "particle_pass.hpp"

namespace granudamp {

// A contact's history (ContactHistory) as doubles: spring x, y, z, tangential force x, y, z,
// spring energy, damping force.
inline constexpr int kHistoryDoubles = 8;
// What a contact pushes on its first particle, written by the stage and summed by the
// particles: the force x, y, z (the second particle takes its opposite), 0, and the torque's
// arm n x F_t (each particle's torque is its radius times the arm, eq. (11)), 0; zero while
// apart. A record of 64 bytes, like the history: one vector a contact.
inline constexpr int kPushDoubles = 8;

// The particles, column-major 3 x N where three numbers a particle.
struct ParticleColumns {
  const double* position;  // m, 3 a particle
  const double* velocity;  // m/s, 3 a particle (half step)
  const double* spin;      // rad/s, 3 a particle
  const double* radius;    // m
  const int* species;
};

// The contact coefficients a stage reads: PairCoefficients as 8 doubles each, between
// species (si * speciesCount + sj) or of each species against the walls.
struct CoefficientTable {
  const double* values;
  int speciesCount;
};
inline constexpr int kCoefficientDoubles = 8;

// The pair contacts: one entry a pair in the neighbour list (first < second), in row order.
struct PairColumns {
  const int* first;
  const int* second;
  const unsigned char* touching;  // 1 while in contact after the last evaluation
  double* history;                // kHistoryDoubles an entry
  double* push;                   // kPushDoubles an entry
};

// The wall contacts: six slots a particle (slot 6 i + w, walls -x, +x, -y, +y, -z, +z).
struct WallColumns {
  const unsigned char* touching;  // a particle's bits: wall w touched after the last evaluation
  double* history;                // kHistoryDoubles a slot
  double* push;                   // kPushDoubles a slot
  double extent[3];               // m, L, H, W
  double offset[3];               // m, the cavity's position in the lab
  double velocity[3];             // m/s, the cavity's (half step)
};

// Entries [begin, end) in contact or in contact at the last evaluation, in order, into
// `active`; returns how many.
using SelectPairs = int (*)(const ParticleColumns& particles, const PairColumns& pairs,
                            int begin, int end, int* active);
// A wall contact as a stage names it: particle i against wall w (its slot is 6 i + w).
inline constexpr int wallContact(int i, int wall) { return 8 * i + wall; }

// The wall contacts of particles [begin, end) in contact or in contact at the last
// evaluation (wallContact), in slot order, into `active`; returns how many. Sets outside[i]
// for a particle past a wall.
using SelectWalls = int (*)(const ParticleColumns& particles, const WallColumns& walls,
                            int begin, int end, int* active, char* outside);
// One batch (count <= ContactLanes::kWidth) of the contacts `active` names: their geometry
// and history into the lanes, the contact law, the history and push back in place. The lanes
// keep the overlap (delta <= 0: the contact ended) and the works for the caller's ledger.
using PairBatch = void (*)(const ParticleColumns& particles, const CoefficientTable& table,
                           const PairColumns& pairs, const int* active, int count,
                           ContactLanes& lanes, double dt, double slipVelocity);
using WallBatch = void (*)(const ParticleColumns& particles, const CoefficientTable& table,
                           const WallColumns& walls, const int* active, int count,
                           ContactLanes& lanes, double dt, double slipVelocity);

// A scene's stage kernels: one model at one precision, for this machine (laneKernel's choice).
struct StageKernels {
  SelectPairs selectPairs;
  SelectWalls selectWalls;
  PairBatch pairBatch;
  WallBatch wallBatch;
  AdvanceParticles advance;
  FinishParticles finish;
};
StageKernels stageKernels(const AnyContactModel& model,
                          ForcePrecision precision = ForcePrecision::Double);

}  // namespace granudamp

namespace granudamp::lane_isa {
// The batch kernels of each model (AnyContactModel's order), a table a precision, and the
// selections, one set an instruction set.
using PairBatchTable = std::array<PairBatch, std::variant_size_v<AnyContactModel>>;
using WallBatchTable = std::array<WallBatch, std::variant_size_v<AnyContactModel>>;
struct StageTables {
  SelectPairs selectPairs;
  SelectWalls selectWalls;
  std::array<PairBatchTable, 2> pairBatch;  // a table a precision
  std::array<WallBatchTable, 2> wallBatch;
  std::array<AdvanceParticles, 2> advance;  // without and with rotation
  std::array<FinishParticles, 2> finish;
};
const StageTables& portableStages();
const StageTables& avx512Stages();  // only in builds with GRANUDAMP_HAVE_AVX512
}  // namespace granudamp::lane_isa

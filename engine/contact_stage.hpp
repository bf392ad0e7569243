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
  unsigned char* touching;        // 1 while in contact after the last evaluation
  double* history;                // kHistoryDoubles an entry
  double* push;                   // kPushDoubles an entry
  const int* incomingSlot;        // entry k's push again, for its second particle:
  double* pushIncoming;           // kPushDoubles at slot incomingSlot[k]
};

// The wall contacts: six slots a particle (slot 6 i + w, walls -x, +x, -y, +y, -z, +z); a
// stage names wall w of particle i as 8 i + w.
struct WallColumns {
  unsigned char* touching;        // a particle's bits: wall w touched after the last evaluation
  double* history;                // kHistoryDoubles a slot
  double* push;                   // kPushDoubles a slot
  double extent[3];               // m, L, H, W
  double offset[3];               // m, the cavity's position in the lab
  double velocity[3];             // m/s, the cavity's (half step)
};

// What a contact stage adds up, contact by contact in contact order (so that any team gives
// the one-thread sums): the dissipation by ledger block, the largest overlap, and for the
// walls each touching particle's x force on them.
struct StageTally {
  DissipationSums* blocks;  // by block of kLedgerBlock particles, zeroed by the caller
  // The largest overlap as a fraction of the smaller radius: its contact (j < 0: wall
  // -(j + 1)) and its overlap (m). The stage raises it by the contact-by-contact loop's rule.
  double worstRatio = 0.0;
  int worstI = -1, worstJ = -1;
  double worstDelta = 0.0;
  // Walls: the x force (N) of each particle that touches one, in particle order; the walls
  // touched (bit w); the particle being summed.
  double* wallForceX = nullptr;
  int wallForces = 0;
  unsigned wallsTouched = 0;
  int wallParticle = -1;
};

// A thread's pair contacts: the entries [begin, end) in contact, or in contact at the last
// evaluation, through the lanes 64 at a time (their geometry and history in, the contact
// law, their history and push back in place); then, in entry order, the touching flags and
// the tally. `active` holds end - begin entries.
using PairStage = void (*)(const ParticleColumns& particles, const CoefficientTable& table,
                           const PairColumns& pairs, int begin, int end, int* active,
                           ContactLanes& lanes, double dt, double slipVelocity, StageTally& tally);
// A thread's wall contacts, of particles [begin, end), likewise (`active` holds 6 a
// particle); sets outside[i] for a particle past a wall.
using WallStage = void (*)(const ParticleColumns& particles, const CoefficientTable& table,
                           const WallColumns& walls, int begin, int end, int* active,
                           char* outside, ContactLanes& lanes, double dt, double slipVelocity,
                           StageTally& tally);

// A scene's stage kernels: one model at one precision, for this machine (laneKernel's choice).
struct StageKernels {
  PairStage pairs;
  WallStage walls;
  AdvanceParticles advance;
  FinishParticles finish;
};
StageKernels stageKernels(const AnyContactModel& model,
                          ForcePrecision precision = ForcePrecision::Double);

}  // namespace granudamp

namespace granudamp::lane_isa {
// The contact stages of each model (AnyContactModel's order), a table a precision, and the
// particles' passes, one set an instruction set.
using PairStageTable = std::array<PairStage, std::variant_size_v<AnyContactModel>>;
using WallStageTable = std::array<WallStage, std::variant_size_v<AnyContactModel>>;
struct StageTables {
  std::array<PairStageTable, 2> pairs;  // a table a precision
  std::array<WallStageTable, 2> walls;
  std::array<AdvanceParticles, 2> advance;  // without and with rotation
  std::array<FinishParticles, 2> finish;
};
const StageTables& portableStages();
const StageTables& avx512Stages();  // only in builds with GRANUDAMP_HAVE_AVX512
}  // namespace granudamp::lane_isa

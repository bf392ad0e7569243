#pragma once
// What the stages of one force evaluation share (Box2D's b2StepContext): what they read and
// change, and what each produces for the next, so that no stage leaves results in the world
// for another to find.
#include <vector>

#include "contact_kernel.hpp"
#include "contact_law.hpp"
#include "energy.hpp"
#include "neighbor_list.hpp"
#include "particle_store.hpp"
#include "primary_state.hpp"
#include "scene.hpp"

namespace granudamp {

// Contact coefficients of every pair of species and of each species against the walls,
// resolved once at load.
struct ContactCoefficients {
  int speciesCount = 0;
  std::vector<PairCoefficients> pair;  // [si * speciesCount + sj]
  std::vector<PairCoefficients> wall;  // [s]

  const PairCoefficients& between(int si, int sj) const { return pair[si * speciesCount + sj]; }
};

// The particles' contacts with the six walls, in wall order -x, +x, -y, +y, -z, +z.
struct WallContacts {
  std::vector<ContactHistory> history;  // 6 per particle
  std::vector<double> push;             // 6 per particle, kPushDoubles each (contact_stage.hpp)
  std::vector<unsigned char> touching;  // per particle, bit w set while touching wall w
  std::vector<char> outside;            // per particle: ever left the cavity
  unsigned touched = 0;                 // bit w: wall w was touched in the run
};

// The largest overlap of an evaluation, as a fraction of the smaller radius, and where.
struct WorstOverlap {
  double ratio = 0.0;
  int i = -1;  // particle index
  int j = -1;  // the other particle; j < 0: wall -(j + 1)
};

// The ledger blocks of `particles` (kLedgerBlock, contact_lanes.hpp).
inline int ledgerBlocks(int particles) { return (particles + kLedgerBlock - 1) / kLedgerBlock; }

// What one thread of the contact stages works in.
struct ContactScratch {
  ContactLanes lanes;      // the pair stage's
  ContactLanes wallLanes;  // the wall stage's
  std::vector<int> active;  // the contacts a stage evaluates: entries, then wall slots
  WorstOverlap worst;                       // threads > 1: the thread's own record,
  double worstDelta = 0.0;                  // and its overlap (m)
  unsigned wallsTouched = 0;                // bit w: the thread's particles touch wall w
  // N, the wall force along x of each of the thread's particles that touches a wall, in
  // particle order: wallForceX[0 .. wallForces).
  std::vector<double> wallForceX;
  int wallForces = 0;
  bool flag = false;               // a per-thread answer of the world's stages
};

struct StepContext {
  double dt;  // s; 0: forces of the present state only (no spring advanced, no work booked)
  const Vec3& gravity;  // m/s^2
  ParticleStore& particles;
  NeighborList& neighbors;
  WallContacts& walls;
  const ContactCoefficients& coefficients;
  const CavityGeometry& cavity;
  const PrimaryState& primary;  // the cavity's position and (half-step) velocity
  double slipVelocity;          // m/s, ContactSettings::slipVelocity
  EnergyLedger& ledger;
  std::vector<ContactScratch>& team;  // one a thread: the contact stages run on team.size()
  // Thread t owns particles (and neighbour-list rows) [bounds[t], bounds[t + 1]): whole
  // ledger blocks but the last.
  const std::vector<int>& bounds;
  // A stage's dissipation by ledger block (ledgerBlocks(particles) of them).
  std::vector<DissipationSums>& blockSums;

  // Produced by the contact stages, read by the primary stage and the checks.
  WorstOverlap worst;
  double wallForceX = 0.0;  // N, x force of the walls on the particles
};

}  // namespace granudamp

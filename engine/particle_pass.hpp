#pragma once
// The step's two passes over the particles, each streaming a particle's state once: `advance`
// (the first half kick, the drift, and the neighbour list's rebuild test) and `finish` (the
// particle's force and torque summed from gravity and its contacts' pushes, the finite check,
// the second half kick). Raw columns, no Eigen: compiled for each instruction set like the
// contact stages (contact_stage.hpp).

namespace granudamp {

struct ParticleAdvance {
  const double* force;       // N, 3 a particle, of the last evaluation
  const double* torque;      // N m, 3 a particle
  const double* invMass;     // 1/kg
  const double* invInertia;  // 1/(kg m^2)
  double* velocity;          // m/s, 3 a particle: full step in, half step out
  double* spin;              // rad/s, 3 a particle
  double* position;          // m, 3 a particle
  // m, 3 a particle, at the neighbour list's last build; null: no test (a rebuild is due anyway)
  const double* positionAtBuild;
  double shiftX;      // m, how far the cavity moved along x since that build
  double limit;       // m^2, (skin / 2)^2: a particle moved farther needs a rebuild
  double halfStep;    // s
  double step;        // s
};

struct ParticleFinish {
  const double* mass;        // kg
  const double* invMass;     // 1/kg
  const double* invInertia;  // 1/(kg m^2)
  const double* radius;      // m
  const double* position;    // m, 3 a particle (checked only)
  double* velocity;          // m/s, 3 a particle: half step in, full step out
  double* spin;              // rad/s, 3 a particle
  double* force;             // N, 3 a particle: written
  double* torque;            // N m, 3 a particle: written
  // The pair contacts' pushes (contact_stage.hpp) each particle sums: as the second of a pair,
  // pushIncoming's slots [incomingOffsets[i], incomingOffsets[i+1]), then its own row's
  // entries [rowOffsets[i], rowOffsets[i+1]) in pairPush; then its walls' slots 6 i + w where
  // it touches wall w.
  const int* rowOffsets;
  const int* incomingOffsets;
  const double* pushIncoming;
  const double* pairPush;
  const unsigned char* wallTouching;
  const double* wallPush;
  double gravity[3];  // m/s^2
  double halfStep;    // s; 0: the sums only (forces of a state set by hand)
};

// Particles [begin, end): kicked by half a step, drifted; returns whether one of them moved
// past half the skin since the last build.
using AdvanceParticles = bool (*)(const ParticleAdvance& pass, int begin, int end);
// Particles [begin, end): forces and torques summed (in the order a contact-by-contact loop
// over the rows adds them), then kicked by half a step; returns false when some particle's
// position, force or spin is not finite (that particle is not kicked: the diagnosis names it).
using FinishParticles = bool (*)(const ParticleFinish& pass, int begin, int end);

}  // namespace granudamp

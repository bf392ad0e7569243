#pragma once
// The cavity and the primary system it is fixed to (eq. (1)): their state between steps and
// the primary's stages of a step. Its parameters are PrimarySystem (scene.hpp).
#include <cmath>

#include "energy.hpp"
#include "scene.hpp"

namespace granudamp {

// How the cavity moves during the current phase.
enum class CavityDrive {
  Held,       // at rest at x = 0 (settling)
  Harmonic,   // X = a sin(w t): the "prescribed" mode
  Coupled,    // the primary mass of eq. (1), driven through its support u = a sin(w t)
};

// a sin(w t): the support u (Coupled) or the cavity X (Harmonic).
struct HarmonicMotion {
  double amplitude = 0.0;  // m, a
  double omega = 0.0;      // rad/s, w = 2 pi f

  double at(double t) const { return amplitude * std::sin(omega * t); }
};

struct PrimaryState {
  CavityDrive drive = CavityDrive::Held;
  double position = 0.0;          // m, X (the primary's displacement in base mode)
  double velocity = 0.0;          // m/s, V; full step between steps, half step inside one
  double force = 0.0;             // N, F on M of eq. (1), last evaluation
  double support = 0.0;           // m, u
  double previousPosition = 0.0;  // m, X one step ago
  double previousSupport = 0.0;   // m, u one step ago
  double wallForceX = 0.0;        // N, x force of the walls on the particles, last evaluation
  double supportForce = 0.0;      // N, k (u - x) + c (u' - x'), last evaluation
  double damperForce = 0.0;       // N, c (u' - x'), last evaluation
};

// The state at the start of a phase (t = 0 there). Only Coupled may start displaced and
// moving; wallForceX is the particles' push at that instant.
PrimaryState startDrive(CavityDrive drive, const PrimarySystem& primary,
                        const HarmonicMotion& excitation, double startPosition,
                        double startVelocity, double wallForceX);

// Half kick of the primary mass (the particles' kick beside it).
void kickPrimary(PrimaryState& s, const PrimarySystem& primary, double halfStep);

// Moves the cavity to the drive's time t (the end of the step); dt: the step.
void moveCavity(PrimaryState& s, const HarmonicMotion& excitation, double t, double dt);

// Takes the walls' x force of a new evaluation: books the walls' work on the particles and
// the primary's forces (dt = 0: a refresh, nothing advanced or booked).
void applyWallForce(PrimaryState& s, const PrimarySystem& primary, double wallForceX, double dt,
                    EnergyLedger& ledger);

// Kinetic (shadow form, as the particles') and spring energy of the primary.
void addPrimaryEnergy(const PrimaryState& s, const PrimarySystem& primary, double dt,
                      EnergyState& e);

}  // namespace granudamp

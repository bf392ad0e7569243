#pragma once
// The cavity and the primary system it is fixed to (eq. (1)): their state between steps and
// the primary's stages of a step. Its parameters are PrimarySystem (scene.hpp).
#include <array>
#include <cmath>

#include "drive_signal.hpp"
#include "energy.hpp"
#include "scene.hpp"

namespace granudamp {

// How the cavity moves during the current phase.
enum class CavityDrive {
  Held,        // at rest at x = 0 (settling)
  Prescribed,  // X = s(t): the "prescribed" mode
  Coupled,     // the primary mass of eq. (1), its support or itself driven by s(t)
};

// What the signal drives in the Coupled drive.
enum class SignalTarget {
  Support,  // u = s(t) (base; a free decay is a support at rest)
  Mass,     // F = s(t) on M, the support fixed at u = 0
};

// The coupled primary's load besides the support: what it is driven by, and the constant
// force along the drive that holds the bed's weight (N; nonzero only in vertical shaking,
// where x is measured from the static equilibrium of M and the bed at rest).
struct PrimaryLoad {
  SignalTarget target = SignalTarget::Support;
  double preload = 0.0;
};

struct PrimaryState {
  CavityDrive drive = CavityDrive::Held;
  SignalTarget target = SignalTarget::Support;
  double preload = 0.0;           // N, PrimaryLoad::preload
  double position = 0.0;          // m, X (the primary's displacement in base mode)
  double velocity = 0.0;          // m/s, V; full step between steps, half step inside one
  double force = 0.0;             // N, F on M of eq. (1), last evaluation
  double support = 0.0;           // m, u
  double previousPosition = 0.0;  // m, X one step ago
  double previousSupport = 0.0;   // m, u one step ago
  double wallForceX = 0.0;        // N, x force of the walls on the particles, last evaluation
  double supportForce = 0.0;      // N, k (u - x) + c (u' - x'), last evaluation
  double damperForce = 0.0;       // N, c (u' - x'), last evaluation
  double drivingForce = 0.0;      // N, F = s(t) on M (SignalTarget::Mass), last evaluation
  // A structure of several modes (scene.hpp): position and velocity above are the cavity's
  // X = rigidShare u + sum phi q and its velocity, force and supportForce unused; each mode's
  // q, q' (half step inside a step), total force, support force k (p u - q) + c (p u' - q')
  // and damper force c (p u' - q'), at the last evaluation. Fixed arrays: the state stays POD.
  std::array<double, kMaxModes> modePosition{}, modeVelocity{}, modeForce{}, modeSupportForce{},
      modeDamperForce{};
  double supportRate = 0.0;  // m/s, u' at the last move (the cavity velocity's rigid part)
};

// Each mode's q and q' at the start of a coupled phase of several modes (the cavity's X and V
// follow from them; one mode starts from the cavity's).
struct ModalStart {
  std::array<double, kMaxModes> position{}, velocity{};
};

// The state at the start of a phase (t = 0 there). Only Coupled may start displaced and
// moving (several modes: as `modes` says); wallForceX is the particles' push at that instant.
PrimaryState startDrive(CavityDrive drive, const PrimaryLoad& load, const PrimarySystem& primary,
                        const DriveSignal& signal, double startPosition, double startVelocity,
                        const ModalStart& modes, double wallForceX);

// Half kick of the primary mass, or of each mode (the particles' kick beside it).
void kickPrimary(PrimaryState& s, const PrimarySystem& primary, double halfStep);

// Moves the cavity to the drive's time t (the end of the step); dt: the step.
void moveCavity(PrimaryState& s, const PrimarySystem& primary, const DriveSignal& signal,
                double t, double dt);

// Takes the walls' x force of a new evaluation: books the walls' work on the particles and
// the primary's forces (dt = 0: a refresh, nothing advanced or booked).
// t: the drive's time of the evaluation (the driving force's).
void applyWallForce(PrimaryState& s, const PrimarySystem& primary, const DriveSignal& signal,
                    double t, double wallForceX, double dt, EnergyLedger& ledger);

// Kinetic (shadow form, as the particles') and spring energy of the primary (the spring's
// about the static equilibrium: 1/2 k (x - u)^2 - P x, P the preload), summed over the modes
// of several (1/2 k (q - p u)^2 - phi P q each).
void addPrimaryEnergy(const PrimaryState& s, const PrimarySystem& primary, double dt,
                      EnergyState& e);

}  // namespace granudamp

#include "primary_state.hpp"

namespace granudamp {

PrimaryState startDrive(CavityDrive drive, const PrimarySystem& primary,
                        const HarmonicMotion& excitation, double startPosition,
                        double startVelocity, double wallForceX) {
  PrimaryState s;
  s.drive = drive;
  s.position = s.previousPosition = startPosition;
  s.velocity = startVelocity;
  s.wallForceX = wallForceX;
  if (drive == CavityDrive::Coupled) {
    // At t = 0 the support is at u = 0 moving at a w.
    s.damperForce = primary.damping * (excitation.amplitude * excitation.omega - startVelocity);
    s.supportForce = s.damperForce - primary.stiffness * startPosition;
    s.force = s.supportForce - wallForceX;
  }
  return s;
}

void kickPrimary(PrimaryState& s, const PrimarySystem& primary, double halfStep) {
  if (s.drive == CavityDrive::Coupled) s.velocity += halfStep * s.force / primary.mass;
}

void moveCavity(PrimaryState& s, const HarmonicMotion& excitation, double t, double dt) {
  s.previousPosition = s.position;
  s.previousSupport = s.support;
  switch (s.drive) {
    case CavityDrive::Held:
      break;
    case CavityDrive::Harmonic:
      s.position = excitation.at(t);
      s.velocity = (s.position - s.previousPosition) / dt;  // half step, consistent with the drift
      break;
    case CavityDrive::Coupled:
      s.position += dt * s.velocity;
      s.support = excitation.at(t);
      break;
  }
}

void applyWallForce(PrimaryState& s, const PrimarySystem& primary, double wallForceX, double dt,
                    EnergyLedger& ledger) {
  // The walls move only along x, so only the x force does work on the particles.
  if (dt > 0.0) {
    ledger.wallWork += 0.5 * (s.wallForceX + wallForceX) * (s.position - s.previousPosition);
  }
  s.wallForceX = wallForceX;
  if (s.drive != CavityDrive::Coupled) {
    s.force = 0.0;
    return;
  }
  if (dt == 0.0) {  // a refresh: keep the forces of the last step, only the walls changed
    s.force = s.supportForce - s.wallForceX;
    return;
  }
  const double du = s.support - s.previousSupport;
  const double dx = s.position - s.previousPosition;
  const double damper = primary.damping * (du / dt - s.velocity);  // half-step velocities
  const double supportForce = primary.stiffness * (s.support - s.position) + damper;
  ledger.supportWork += 0.5 * (s.supportForce + supportForce) * du;
  ledger.primaryDamping += 0.5 * (s.damperForce + damper) * (du - dx);
  s.supportForce = supportForce;
  s.damperForce = damper;
  s.force = supportForce - s.wallForceX;  // F of eq. (1): the particles push the walls
}

void addPrimaryEnergy(const PrimaryState& s, const PrimarySystem& primary, double dt,
                      EnergyState& e) {
  if (s.drive != CavityDrive::Coupled) return;
  const double shadow = dt * dt / 8.0;
  e.primaryKinetic =
      0.5 * primary.mass * s.velocity * s.velocity - shadow * s.force * s.force / primary.mass;
  e.primarySpring =
      0.5 * primary.stiffness * (s.position - s.support) * (s.position - s.support);
}

}  // namespace granudamp

#include "primary_state.hpp"

namespace granudamp {

PrimaryState startDrive(CavityDrive drive, const PrimaryLoad& load, const PrimarySystem& primary,
                        const DriveSignal& signal, double startPosition, double startVelocity,
                        double wallForceX) {
  PrimaryState s;
  s.drive = drive;
  s.position = s.previousPosition = startPosition;
  s.velocity = startVelocity;
  s.wallForceX = wallForceX;
  if (drive == CavityDrive::Coupled) {
    s.target = load.target;
    s.preload = load.preload;
    // At t = 0 a support on the signal is at u = s(0) moving at s'(0).
    const bool onSupport = s.target == SignalTarget::Support;
    s.support = s.previousSupport = onSupport ? signal.at(0.0) : 0.0;
    s.drivingForce = onSupport ? 0.0 : signal.at(0.0);
    s.damperForce = primary.damping * ((onSupport ? signal.rate(0.0) : 0.0) - startVelocity);
    s.supportForce = s.damperForce + primary.stiffness * (s.support - startPosition);
    s.force = s.supportForce + s.drivingForce + s.preload - wallForceX;
  }
  return s;
}

void kickPrimary(PrimaryState& s, const PrimarySystem& primary, double halfStep) {
  if (s.drive == CavityDrive::Coupled) s.velocity += halfStep * s.force / primary.mass;
}

void moveCavity(PrimaryState& s, const DriveSignal& signal, double t, double dt) {
  s.previousPosition = s.position;
  s.previousSupport = s.support;
  switch (s.drive) {
    case CavityDrive::Held:
      break;
    case CavityDrive::Prescribed:
      s.position = signal.at(t);
      s.velocity = (s.position - s.previousPosition) / dt;  // half step, consistent with the drift
      break;
    case CavityDrive::Coupled:
      s.position += dt * s.velocity;
      if (s.target == SignalTarget::Support) s.support = signal.at(t);
      break;
  }
}

void applyWallForce(PrimaryState& s, const PrimarySystem& primary, const DriveSignal& signal,
                    double t, double wallForceX, double dt, EnergyLedger& ledger) {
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
    s.force = s.supportForce + s.drivingForce + s.preload - s.wallForceX;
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
  if (s.target == SignalTarget::Mass) {
    const double drivingForce = signal.at(t);
    ledger.forceWork += 0.5 * (s.drivingForce + drivingForce) * dx;
    s.drivingForce = drivingForce;
  }
  // F of eq. (1): the particles push the walls.
  s.force = supportForce + s.drivingForce + s.preload - s.wallForceX;
}

void addPrimaryEnergy(const PrimaryState& s, const PrimarySystem& primary, double dt,
                      EnergyState& e) {
  if (s.drive != CavityDrive::Coupled) return;
  const double shadow = dt * dt / 8.0;
  e.primaryKinetic =
      0.5 * primary.mass * s.velocity * s.velocity - shadow * s.force * s.force / primary.mass;
  e.primarySpring =
      0.5 * primary.stiffness * (s.position - s.support) * (s.position - s.support) -
      s.preload * s.position;
}

}  // namespace granudamp

#include "primary_state.hpp"

namespace granudamp {

namespace {

bool severalModes(const PrimarySystem& p) { return !p.moreModes.empty(); }

// X = rigidShare u + sum phi q.
double cavityPosition(const PrimaryState& s, const PrimarySystem& p) {
  double x = rigidShare(p) * s.support;
  for (int i = 0; i < modeCount(p); ++i) x += mode(p, i).shape * s.modePosition[i];
  return x;
}

// The cavity's velocity of the modes' q' and the support's u'.
double cavityVelocity(const PrimaryState& s, const PrimarySystem& p) {
  double v = rigidShare(p) * s.supportRate;
  for (int i = 0; i < modeCount(p); ++i) v += mode(p, i).shape * s.modeVelocity[i];
  return v;
}

// Mode i's total force: its support's, p F of a force drive, phi times the preload less the
// walls' push on the particles (the bed's force on the cavity).
void sumModeForces(PrimaryState& s, const PrimarySystem& p) {
  for (int i = 0; i < modeCount(p); ++i) {
    const StructureMode& m = mode(p, i);
    s.modeForce[i] = s.modeSupportForce[i] + m.participation * s.drivingForce +
                     m.shape * (s.preload - s.wallForceX);
  }
}

// startDrive's coupled phase of several modes.
void startModes(PrimaryState& s, const PrimarySystem& p, const ModalStart& start) {
  for (int i = 0; i < modeCount(p); ++i) {
    const StructureMode& m = mode(p, i);
    s.modePosition[i] = start.position[i];
    s.modeVelocity[i] = start.velocity[i];
    s.modeDamperForce[i] = m.damping * (m.participation * s.supportRate - start.velocity[i]);
    s.modeSupportForce[i] =
        s.modeDamperForce[i] + m.stiffness * (m.participation * s.support - start.position[i]);
  }
  sumModeForces(s, p);
  s.position = s.previousPosition = cavityPosition(s, p);
  s.velocity = cavityVelocity(s, p);
}

// applyWallForce's step of several modes (the half-step q' of the drift): the support's work
// through each mode and on the walls' rigid share, each damper's, the force drive's.
void stepModes(PrimaryState& s, const PrimarySystem& p, double previousWallForceX,
               double drivingForce, double dt, EnergyLedger& ledger) {
  const double du = s.support - s.previousSupport;
  ledger.supportWork += 0.5 * (previousWallForceX + s.wallForceX) * rigidShare(p) * du;
  for (int i = 0; i < modeCount(p); ++i) {
    const StructureMode& m = mode(p, i);
    const double dq = dt * s.modeVelocity[i];
    const double damper = m.damping * (m.participation * du / dt - s.modeVelocity[i]);
    const double support =
        m.stiffness * (m.participation * s.support - s.modePosition[i]) + damper;
    ledger.supportWork += m.participation * 0.5 * (s.modeSupportForce[i] + support) * du;
    ledger.primaryDamping += 0.5 * (s.modeDamperForce[i] + damper) * (m.participation * du - dq);
    ledger.forceWork += 0.5 * (s.drivingForce + drivingForce) * m.participation * dq;
    s.modeSupportForce[i] = support;
    s.modeDamperForce[i] = damper;
  }
  s.drivingForce = drivingForce;
  sumModeForces(s, p);
}

}  // namespace

PrimaryState startDrive(CavityDrive drive, const PrimaryLoad& load, const PrimarySystem& primary,
                        const DriveSignal& signal, double startPosition, double startVelocity,
                        const ModalStart& modes, double wallForceX) {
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
    if (severalModes(primary)) {
      s.supportRate = onSupport ? signal.rate(0.0) : 0.0;
      startModes(s, primary, modes);
      return s;
    }
    s.damperForce = primary.damping * ((onSupport ? signal.rate(0.0) : 0.0) - startVelocity);
    s.supportForce = s.damperForce + primary.stiffness * (s.support - startPosition);
    s.force = s.supportForce + s.drivingForce + s.preload - wallForceX;
  }
  return s;
}

void kickPrimary(PrimaryState& s, const PrimarySystem& primary, double halfStep) {
  if (s.drive != CavityDrive::Coupled) return;
  if (!severalModes(primary)) {
    s.velocity += halfStep * s.force / primary.mass;
    return;
  }
  for (int i = 0; i < modeCount(primary); ++i) {
    s.modeVelocity[i] += halfStep * s.modeForce[i] / mode(primary, i).mass;
  }
  // The full-step velocity after the second kick (moveCavity sets the drift's after the first).
  s.velocity = cavityVelocity(s, primary);
}

void moveCavity(PrimaryState& s, const PrimarySystem& primary, const DriveSignal& signal,
                double t, double dt) {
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
      if (!severalModes(primary)) {
        s.position += dt * s.velocity;
        if (s.target == SignalTarget::Support) s.support = signal.at(t);
        break;
      }
      for (int i = 0; i < modeCount(primary); ++i) s.modePosition[i] += dt * s.modeVelocity[i];
      if (s.target == SignalTarget::Support) {
        s.support = signal.at(t);
        s.supportRate = signal.rate(t);
      }
      s.position = cavityPosition(s, primary);
      s.velocity = (s.position - s.previousPosition) / dt;  // half step, as the prescribed drive's
      break;
  }
}

void applyWallForce(PrimaryState& s, const PrimarySystem& primary, const DriveSignal& signal,
                    double t, double wallForceX, double dt, EnergyLedger& ledger) {
  // The walls move only along x, so only the x force does work on the particles.
  if (dt > 0.0) {
    ledger.wallWork += 0.5 * (s.wallForceX + wallForceX) * (s.position - s.previousPosition);
  }
  const double previousWallForceX = s.wallForceX;
  s.wallForceX = wallForceX;
  if (s.drive != CavityDrive::Coupled) {
    s.force = 0.0;
    return;
  }
  if (severalModes(primary)) {
    if (dt == 0.0) {
      sumModeForces(s, primary);
    } else {
      const double drivingForce = s.target == SignalTarget::Mass ? signal.at(t) : 0.0;
      stepModes(s, primary, previousWallForceX, drivingForce, dt, ledger);
    }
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
  if (severalModes(primary)) {
    for (int i = 0; i < modeCount(primary); ++i) {
      const StructureMode& m = mode(primary, i);
      const double v = s.modeVelocity[i], f = s.modeForce[i];
      const double stretch = s.modePosition[i] - m.participation * s.support;
      e.primaryKinetic += 0.5 * m.mass * v * v - shadow * f * f / m.mass;
      e.primarySpring +=
          0.5 * m.stiffness * stretch * stretch - m.shape * s.preload * s.modePosition[i];
    }
    return;
  }
  e.primaryKinetic =
      0.5 * primary.mass * s.velocity * s.velocity - shadow * s.force * s.force / primary.mass;
  e.primarySpring =
      0.5 * primary.stiffness * (s.position - s.support) * (s.position - s.support) -
      s.preload * s.position;
}

}  // namespace granudamp

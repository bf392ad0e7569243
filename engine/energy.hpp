#pragma once
// Energy bookkeeping. Work and dissipation are accumulated every step with the trapezoid
// rule on the forces the integrator actually applied, so that with the velocity-Verlet
// identity  dKE_shadow = sum (F_n + F_n+1)/2 . dx  (exact, see docs/physics.md) the balance
// only shows the integrator's true error in the conservative forces.

namespace granudamp {

// Accumulated over the run (J).
struct EnergyLedger {
  double supportWork = 0.0;     // work put in by the moving support (base) through k and c
  double forceWork = 0.0;       // work put in by a force on the mass (force mode)
  double wallWork = 0.0;        // work done by the moving cavity walls on the particles
  double normalDamping = 0.0;   // dissipated by eq. (8) damping
  double friction = 0.0;        // dissipated tangentially (slip, tangential dashpot)
  double primaryDamping = 0.0;  // dissipated in the primary damper c
};

// Stored energy at one instant (J).
struct EnergyState {
  double translational = 0.0;   // particles, shadow form 1/2 m v^2 - dt^2 |F|^2 / (8 m)
  double rotational = 0.0;      // particles, same form with I, omega, T
  double gravity = 0.0;         // -m g . p, zero at the lab origin (the cavity floor at rest)
  double normalElastic = 0.0;   // 2/5 kn delta^2.5 over contacts
  double tangentialElastic = 0.0;  // 1/2 k_t |xi|^2 over contacts
  double primaryKinetic = 0.0;  // shadow form, base mode
  double primarySpring = 0.0;   // 1/2 k (x - u)^2 - P x (P: the bed's weight, vertical)

  double total() const {
    return translational + rotational + gravity + normalElastic + tangentialElastic +
           primaryKinetic + primarySpring;
  }
};

}  // namespace granudamp

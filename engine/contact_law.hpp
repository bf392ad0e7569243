#pragma once
// Coefficients of the normal and tangential contact laws, resolved once per pair of
// species (and species-wall) at load, and the closed-form relations used to choose them.
#include <limits>

#include "material.hpp"
#include "scene.hpp"

namespace granudamp {

// Everything the contact kernel needs for one pair type; see docs/physics.md.
struct PairCoefficients {
  double kn = 0.0;     // N/m^1.5, Hertz spring: F_el = kn delta^1.5, eq. (3), (6), (7)
  double dampN = 0.0;  // kg^0.5 N^0.5 m^-0.75, D_N = dampN delta^0.25 deltaDot, eq. (8)
  double kt = 0.0;     // N/m^1.5, Mindlin tangential stiffness k_t = kt sqrt(delta)
  double dampT = 0.0;  // tangential dashpot eta_t = dampT delta^0.25 (Tsuji et al. 1992)
  double mu = 0.0;     // Coulomb friction coefficient, eq. (9)
  double slipDashpot = 0.0;  // 1: in slip the spring also leaves out the dashpot's force
  double effMass = 0.0;    // kg, m_i m_j / (m_i + m_j); m_i for a wall
  double effRadius = 0.0;  // m, r_i r_j / (r_i + r_j); r_i for a wall
};

inline constexpr double kInfinite = std::numeric_limits<double>::infinity();

// 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j): the modulus combination of eqs. (6), (7).
double effectiveModulus(const Material& a, const Material& b);
// 1 / ((2 - nu_i)/G_i + (2 - nu_j)/G_j), G = E / (2 (1 + nu)): Mindlin's shear combination.
double effectiveShearModulus(const Material& a, const Material& b);

// Coefficients for particle i against particle j, or against a wall when radiusJ and massJ
// are kInfinite. givenKn, when set, replaces eq. (6)/(7) (Table 1 gives kn directly); the
// tangential stiffness then keeps Mindlin's ratio to the normal stiffness.
PairCoefficients makePairCoefficients(double radiusI, double massI, const Material& matI,
                                      double radiusJ, double massJ, const Material& matJ,
                                      const ContactSettings& settings,
                                      std::optional<double> givenKn);

// Restitution implied by Tsuji's alpha for the law used here: Hertz + eq. (8) with the total
// normal force clipped at zero (no adhesion). Depends on alpha only (the collision scales out);
// computed by integrating the dimensionless collision s'' = -s^1.5 - alpha s^0.25 s'.
double restitutionFromAlpha(double alpha);
// Inverse of restitutionFromAlpha, for 0 < e <= 1.
double alphaFromRestitution(double restitution);
// The unclipped law's exact relation e = exp(-pi alpha / sqrt(5 - alpha^2)), for reference.
double restitutionFromAlphaUnclipped(double alpha);

// Elastic Hertz collision at approach speed v: peak overlap (5 m v^2 / (4 kn))^(2/5) and
// duration 2.9432 delta_max / v.
double hertzPeakOverlap(double kn, double effMass, double speed);
double hertzContactTime(double kn, double effMass, double speed);

}  // namespace granudamp

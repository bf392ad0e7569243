#include "contact_law.hpp"

#include <cmath>
#include <stdexcept>

namespace granudamp {

double effectiveModulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                (1.0 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
}

double effectiveShearModulus(const Material& a, const Material& b) {
  const double shearA = a.youngsModulus / (2.0 * (1.0 + a.poissonRatio));
  const double shearB = b.youngsModulus / (2.0 * (1.0 + b.poissonRatio));
  return 1.0 / ((2.0 - a.poissonRatio) / shearA + (2.0 - b.poissonRatio) / shearB);
}

PairCoefficients makePairCoefficients(double radiusI, double massI, const Material& matI,
                                      double radiusJ, double massJ, const Material& matJ,
                                      const ContactSettings& settings,
                                      std::optional<double> givenKn) {
  PairCoefficients c;
  c.effRadius = std::isinf(radiusJ) ? radiusI : radiusI * radiusJ / (radiusI + radiusJ);
  c.effMass = std::isinf(massJ) ? massI : massI * massJ / (massI + massJ);
  const double eStar = effectiveModulus(matI, matJ);
  c.kn = (givenKn ? *givenKn : 4.0 / 3.0 * std::sqrt(c.effRadius) * eStar) *  // eq. (6), (7)
         settings.stiffnessScale;
  // Mindlin: k_t = 8 G* a with contact radius a = sqrt(R* delta), while the Hertz normal
  // tangent stiffness is dF/ddelta = 2 E* a. Keeping the ratio 4 G*/E* lets a directly given
  // kn (Table 1) carry the same tangential-to-normal ratio as the materials imply.
  const double ratio = 4.0 * effectiveShearModulus(matI, matJ) / eStar;
  c.kt = ratio * 1.5 * c.kn;
  c.dampN = settings.alpha * std::sqrt(c.effMass * c.kn);  // eq. (8) with m_eff
  c.dampT = settings.alpha * std::sqrt(c.effMass * c.kt);
  c.mu = settings.friction;
  c.slipDashpot = settings.slipSpringLessDashpot ? 1.0 : 0.0;
  return c;
}

namespace {

// Dimensionless collision: s = delta / L, tau = t v0 / L with L = (m v0^2 / kn)^(2/5);
// s'' = -s^1.5 - alpha s^0.25 s', s(0) = 0, s'(0) = 1. Returns -s' when the contact ends: when
// the clipped force vanishes while separating (the particle then leaves at constant speed).
double dimensionlessRebound(double alpha) {
  const auto accel = [alpha](double s, double v) {
    const double root = std::sqrt(std::max(s, 0.0));
    const double f = -s * root - alpha * std::sqrt(root) * v;
    return (f > 0.0 && v < 0.0) ? 0.0 : f;  // clipped: the surfaces never pull
  };
  // RK4; h = 1e-4 gives e to about 1e-7 (checked against h = 2e-5).
  const double h = 1.0e-4;
  double s = 0.0, v = 1.0;
  for (int step = 0; step < 10'000'000; ++step) {
    const double k1s = v, k1v = accel(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = accel(s + 0.5 * h * k1s, v + 0.5 * h * k1v);
    const double k3s = v + 0.5 * h * k2v, k3v = accel(s + 0.5 * h * k2s, v + 0.5 * h * k2v);
    const double k4s = v + h * k3v, k4v = accel(s + h * k3s, v + h * k3v);
    const double sNext = s + h / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s);
    const double vNext = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (vNext < 0.0 && (sNext <= 0.0 || accel(sNext, vNext) == 0.0)) {
      return -vNext;
    }
    s = sNext;
    v = vNext;
  }
  throw std::runtime_error("restitutionFromAlpha: collision did not end");
}

}  // namespace

double restitutionFromAlpha(double alpha) {
  if (alpha == 0.0) return 1.0;
  // A collision integrated (some 30,000 steps): a study resolves every point's case with the
  // same few alphas, so each thread keeps its last answer (a pure function: the same bits).
  thread_local double lastAlpha = 0.0, lastRestitution = 1.0;
  if (alpha != lastAlpha) {
    lastRestitution = dimensionlessRebound(alpha);
    lastAlpha = alpha;
  }
  return lastRestitution;
}

double restitutionFromAlphaUnclipped(double alpha) {
  return std::exp(-M_PI * alpha / std::sqrt(5.0 - alpha * alpha));
}

double alphaFromRestitution(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument("restitution must be in (0, 1]");
  }
  if (restitution == 1.0) return 0.0;
  // Some 40 collisions integrated a call: kept as restitutionFromAlpha keeps its own.
  thread_local double lastRestitution = 0.0, lastAlpha = 0.0;
  if (restitution == lastRestitution) return lastAlpha;
  // e(alpha) decreases monotonically; bracket, then bisect on log(e), which is near linear.
  double lo = 0.0, hi = 1.0;
  while (restitutionFromAlpha(hi) > restitution) hi *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitutionFromAlpha(mid) > restitution ? lo : hi) = mid;
  }
  lastRestitution = restitution;
  lastAlpha = 0.5 * (lo + hi);
  return lastAlpha;
}

double hertzPeakOverlap(double kn, double effMass, double speed) {
  return std::pow(1.25 * effMass * speed * speed / kn, 0.4);
}

double hertzContactTime(double kn, double effMass, double speed) {
  // 2 * integral_0^1 ds / sqrt(1 - s^2.5) = 2 * 0.4 * B(0.4, 0.5) = 2.94328...
  constexpr double kDurationFactor = 2.9432751843247;
  return kDurationFactor * hertzPeakOverlap(kn, effMass, speed) / speed;
}

}  // namespace granudamp

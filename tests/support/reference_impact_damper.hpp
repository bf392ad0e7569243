#pragma once
// Closed-form references for the primary system, independent of the engine:
//  - the bare base-excited oscillator of eq. (1) with F = 0;
//  - Masri and Caughey's (1966) symmetric two-impacts-per-cycle motion of a single-particle
//    impact damper (instantaneous impacts with restitution e, free flight between them);
//  - the same motion in a rigid cavity moved harmonically (the prescribed mode).
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <optional>
#include <vector>

namespace granudamp::reference {

struct Oscillator {
  double mass, stiffness, damping;  // M, k, c
};

// x / u in the steady state of M x'' + c x' + k x = c u' + k u: for u = a sin(w t),
// x = a Im(H e^(i w t)).
inline std::complex<double> baseExcitedResponse(const Oscillator& o, double omega) {
  return std::complex<double>(o.stiffness, o.damping * omega) /
         std::complex<double>(o.stiffness - o.mass * omega * omega, o.damping * omega);
}

// Steady amplitude of x for u = a sin(w t).
inline double baseExcitedAmplitude(const Oscillator& o, double amplitude, double omega) {
  return amplitude * std::abs(baseExcitedResponse(o, omega));
}

struct TwoImpactSolution {
  double phase;       // rad, w t of the impact on the +x wall
  double x1;          // m, primary displacement at that impact
  double rms;         // m, r.m.s. of x over a period
  double particleSpeed;  // m/s, particle speed between impacts
};

// State propagator of the free damped oscillator over time tau: [x, v] -> Phi [x, v].
inline Eigen::Matrix2d freePropagator(const Oscillator& o, double tau) {
  const double wn = std::sqrt(o.stiffness / o.mass);
  const double sigma = o.damping / (2.0 * o.mass);
  const double wd = std::sqrt(wn * wn - sigma * sigma);
  const double decay = std::exp(-sigma * tau), c = std::cos(wd * tau), s = std::sin(wd * tau);
  Eigen::Matrix2d phi;
  phi << c + sigma / wd * s, s / wd, -wn * wn / wd * s, c - sigma / wd * s;
  return decay * phi;
}

// The two-impact motion with impact phase `root` and unknowns z (x1, v-, v+, y; the
// primary's steady response amp sin(w t + lag)) if it is physical: the particle leaves the +x
// wall towards -x and never reaches a wall between the two impacts (its position relative to
// the cavity stays inside); then also the r.m.s. of x over a half period (over a period, by
// the antisymmetry).
inline std::optional<TwoImpactSolution> physicalTwoImpact(const Oscillator& o, double d,
                                                          double amp, double lag, double omega,
                                                          double root, const Eigen::Vector4d& z) {
  const double half = M_PI / omega;
  const double x1 = z[0], vPlus = z[2], y = z[3];
  bool valid = y < 0.0 && z[1] < -y;
  double sumSquares = 0.0;
  const int samples = 2000;
  const Eigen::Vector2d sp(amp * std::sin(root + lag), amp * omega * std::cos(root + lag));
  const Eigen::Vector2d transient = Eigen::Vector2d(x1, vPlus) - sp;
  for (int s = 0; s < samples; ++s) {
    const double tau = half * (s + 0.5) / samples;
    const double x = amp * std::sin(root + omega * tau + lag) +
                     (freePropagator(o, tau) * transient)[0];
    sumSquares += x * x;
    const double relative = (x1 + 0.5 * d + y * tau) - x;  // particle minus cavity centre
    if (std::abs(relative) > 0.5 * d * (1.0 + 1e-9) && s > 0 && s < samples - 1) {
      valid = false;
    }
  }
  if (!valid) return std::nullopt;
  return TwoImpactSolution{root, x1, std::sqrt(sumSquares / samples), -y};
}

// All symmetric two-impact solutions for base excitation u = a sin(w t) of a primary carrying
// a particle of mass m in a clearance d (the particle centre's travel between the walls).
// Unknowns at the +x impact: x1, v- and v+ of the primary, the particle's velocity y after it.
// Antisymmetry x(t + T/2) = -x(t) links the impact to the next; the particle's flight across
// the clearance in T/2 closes the system; the impact phase is the root of that last equation.
inline std::vector<TwoImpactSolution> twoImpactSolutions(const Oscillator& o, double m,
                                                         double e, double d, double a,
                                                         double omega) {
  const std::complex<double> h = baseExcitedResponse(o, omega);
  const double amp = a * std::abs(h), lag = std::arg(h);
  const double half = M_PI / omega;
  const Eigen::Matrix2d phi = freePropagator(o, half);
  const double ratio = m / o.mass;

  struct Linear {
    Eigen::Vector4d z;  // x1, v-, v+, y
    double residual;    // 2 x1 + d + y T/2
  };
  const auto solve = [&](double phase) {
    const Eigen::Vector2d sp(amp * std::sin(phase + lag), amp * omega * std::cos(phase + lag));
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    // Phi [x1, v+] + [x1, v-] = (I + Phi) s_p
    A(0, 0) = phi(0, 0) + 1.0; A(0, 2) = phi(0, 1);
    A(1, 0) = phi(1, 0);       A(1, 1) = 1.0; A(1, 2) = phi(1, 1);
    b.head<2>() = (Eigen::Matrix2d::Identity() + phi) * sp;
    // Momentum: M (v+ - v-) = -m (y - (-y))
    A(2, 1) = -1.0; A(2, 2) = 1.0; A(2, 3) = 2.0 * ratio;
    // Restitution: y - v+ = -e (-y - v-)
    A(3, 1) = -e; A(3, 2) = -1.0; A(3, 3) = 1.0 - e;
    Linear l;
    l.z = A.fullPivLu().solve(b);
    l.residual = 2.0 * l.z[0] + d + l.z[3] * half;
    return l;
  };

  std::vector<TwoImpactSolution> out;
  const int scan = 3600;
  double previousPhase = 0.0;
  Linear previous = solve(previousPhase);
  for (int k = 1; k <= scan; ++k) {
    const double phase = 2.0 * M_PI * k / scan;
    const Linear now = solve(phase);
    if ((previous.residual < 0.0) != (now.residual < 0.0)) {
      double lo = previousPhase, hi = phase;
      const bool loNegative = previous.residual < 0.0;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((solve(mid).residual < 0.0) == loNegative ? lo : hi) = mid;
      }
      const double root = 0.5 * (lo + hi);
      const std::optional<TwoImpactSolution> found =
          physicalTwoImpact(o, d, amp, lag, omega, root, solve(root).z);
      if (found) out.push_back(*found);
    }
    previous = now;
    previousPhase = phase;
  }
  return out;
}

// A particle between the walls of a rigid cavity moved as X = a sin(w t) (the prescribed
// mode): the symmetric motion with one impact on each wall per cycle (instantaneous impacts
// with restitution e, free flight between them). The +x wall strikes at phase pi + phi, moving
// towards the particle at V = a w cos(phi); the particle leaves each wall at
// v = V (1 + e) / (1 - e) and crosses the clearance d less the walls' travel in half a period:
// K cos(phi) + 2 sin(phi) = d / a with K = pi (1 + e) / (1 - e). Each impact dissipates
// 1/2 m (1 - e^2) (v + V)^2 = 2 m V^2 (1 + e) / (1 - e), all of it put in by the walls.
// The faster motion (larger V) comes first.
struct RigidCavitySolution {
  double phase;          // rad, w t of the impact on the +x wall, in [0, 2 pi)
  double particleSpeed;  // m/s, v
  double power;          // W, the walls' mean power into the particle
};

inline std::vector<RigidCavitySolution> rigidCavityTwoImpactSolutions(double m, double e,
                                                                      double d, double a,
                                                                      double omega) {
  const double k = M_PI * (1.0 + e) / (1.0 - e);
  const double reach = std::hypot(k, 2.0), tilt = std::atan2(2.0, k);
  std::vector<RigidCavitySolution> out;
  if (d / a > reach) return out;
  for (const double sign : {-1.0, 1.0}) {
    const double phi = tilt + sign * std::acos(d / (a * reach));
    const double wallSpeed = a * omega * std::cos(phi);
    if (wallSpeed <= 0.0) continue;
    const double v = wallSpeed * (1.0 + e) / (1.0 - e);
    // Physical: between the impacts the particle stays inside the walls.
    bool inside = true;
    const double theta = M_PI + phi, half = M_PI / omega;
    for (int s = 1; s < 2000 && inside; ++s) {
      const double tau = half * s / 2000.0;
      const double relative =
          0.5 * d - v * tau - a * (std::sin(theta + omega * tau) - std::sin(theta));
      inside = std::abs(relative) < 0.5 * d;
    }
    if (!inside) continue;
    const double perImpact = 2.0 * m * wallSpeed * wallSpeed * (1.0 + e) / (1.0 - e);
    out.push_back(RigidCavitySolution{std::fmod(theta + 2.0 * M_PI, 2.0 * M_PI), v,
                                      perImpact * omega / M_PI});
  }
  return out;
}

}  // namespace granudamp::reference

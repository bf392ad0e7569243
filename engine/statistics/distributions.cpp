#include "distributions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granudamp {

namespace {

// The regularized incomplete beta I_x(a, b) by its continued fraction (modified Lentz).
double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incompleteBeta(b, a, 1.0 - x);
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
               b * std::log1p(-x)) / a;
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
  double f = d;
  for (int m = 1; m <= 300; ++m) {
    for (const bool even : {true, false}) {
      const double numerator =
          even ? m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m))
               : -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
      d = 1.0 + numerator * d;
      d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
      c = 1.0 + numerator / c;
      if (std::abs(c) < kTiny) c = kTiny;
      f *= c * d;
      if (!even && std::abs(c * d - 1.0) < 1e-15) return front * f;
    }
  }
  return front * f;
}

double studentTCdf(double t, int dof) {
  const double nu = dof;
  const double tail = 0.5 * incompleteBeta(0.5 * nu, 0.5, nu / (nu + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

// The regularized lower incomplete gamma P(a, x): its series below x = a + 1, above it one
// minus the upper's continued fraction (modified Lentz), each where it converges fast.
double lowerIncompleteGamma(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double front = std::exp(a * std::log(x) - x - std::lgamma(a));
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > 1e-17 * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return front * sum;
  }
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, f = d;
  for (int n = 1; n < 1000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    f *= c * d;
    if (std::abs(c * d - 1.0) < 1e-16) break;
  }
  return 1.0 - front * f;
}

// The x in [lo, hi] where the increasing cdf reaches p, by bisection (robust in both tails).
template <class Cdf>
double invert(const Cdf& cdf, double p, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::abs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normalPdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }

double normalQuantile(double p) { return invert(normalCdf, p, -40.0, 40.0); }

double studentTQuantile(double p, int dof) {
  return invert([dof](double t) { return studentTCdf(t, dof); }, p, -1e7, 1e7);
}

double chiSquareCdf(double x, double dof) { return lowerIncompleteGamma(0.5 * dof, 0.5 * x); }

double chiSquareQuantile(double p, double dof) {
  // The quantile lies below mean + 40 standard deviations + 100 for any p that is not 1.
  const double high = dof + 40.0 * std::sqrt(2.0 * dof) + 100.0;
  return invert([dof](double x) { return chiSquareCdf(x, dof); }, p, 0.0, high);
}

double twoSidedQuantile(double confidence, double dof) {
  // Past 1e6 degrees of freedom t's quantile is the normal's to 1e-6 relative; a fractional
  // dof (Welch's) is rounded down, which errs wide.
  const double p = 0.5 * (1.0 + confidence);
  return dof > 1e6 ? normalQuantile(p) : studentTQuantile(p, static_cast<int>(dof));
}

}  // namespace granudamp

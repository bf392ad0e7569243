#pragma once
// The distributions every interval of the tool is built on, the project's only copies: the
// standard normal's distribution, density and quantile, Student's t quantile (its
// distribution function by the incomplete beta's continued fraction, inverted by bisection;
// within 1e-4 of tables) and the chi-square's quantile (the regularized incomplete gamma,
// inverted by bisection).
namespace granudamp {

double normalCdf(double z);
double normalPdf(double z);
double normalQuantile(double p);
double studentTQuantile(double p, int dof);
// A fractional dof is allowed (an equivalent dof, as a Welch spectrum's).
double chiSquareCdf(double x, double dof);
double chiSquareQuantile(double p, double dof);

// The two-sided quantile of an interval at `confidence` with `dof` degrees of freedom: t's
// (a fractional dof rounded down), or the normal's for an infinite (or very large) dof.
double twoSidedQuantile(double confidence, double dof);

}  // namespace granudamp

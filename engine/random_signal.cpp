#include "random_signal.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>
#include <string>

#include "real_fft.hpp"

namespace granudamp {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// A uniform variate in (0, 1] from the top 53 bits (never 0, so that its log is finite).
double unitUniform(std::mt19937_64& random) {
  return (static_cast<double>(random() >> 11) + 1.0) * 0x1.0p-53;
}

// Two independent standard normals (Box-Muller).
std::complex<double> normalPair(std::mt19937_64& random) {
  const double radius = std::sqrt(-2.0 * std::log(unitUniform(random)));
  const double angle = kTwoPi * unitUniform(random);
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

void checkBand(const RandomBand& band, int integrations) {
  if (integrations < 0) throw std::invalid_argument("random signal: integrations < 0");
  if (!(band.level >= 0.0) || !(band.fLow >= 0.0) || !(band.fHigh > band.fLow))
    throw std::invalid_argument(
        "random signal: the band needs level >= 0 and 0 <= fLow < fHigh, got level " +
        std::to_string(band.level) + ", [" + std::to_string(band.fLow) + ", " +
        std::to_string(band.fHigh) + "] Hz");
  if (integrations > 0 && band.fLow <= 0.0)
    throw std::invalid_argument("random signal: an integrated signal's band must start above 0 Hz");
}

int gridCount(double period, double sampleInterval) {
  const double ratio = period / sampleInterval;
  const double n = std::round(ratio);
  if (!(sampleInterval > 0.0) || n < 2.0 || std::abs(ratio - n) > 1e-9 * n)
    throw std::invalid_argument("random signal: the period " + std::to_string(period) +
                                " s is not a whole number of sample intervals " +
                                std::to_string(sampleInterval) + " s");
  if (n > kMaxRandomSamples)
    throw std::invalid_argument("random signal: " + std::to_string(n) + " samples over " +
                                std::to_string(period) + " s, above the limit of " +
                                std::to_string(kMaxRandomSamples));
  return static_cast<int>(n);
}

}  // namespace

double bandVariance(const RandomBand& band, int integrations) {
  checkBand(band, integrations);
  if (integrations == 0) return band.level * (band.fHigh - band.fLow);
  const double power = 1.0 - 2.0 * integrations;  // the integral of f^-2n is f^(1-2n) / (1-2n)
  return band.level / std::pow(kTwoPi, 2.0 * integrations) *
         (std::pow(band.fLow, power) - std::pow(band.fHigh, power)) / (2.0 * integrations - 1.0);
}

RandomSignal::RandomSignal(const RandomBand& band, int integrations, double period,
                           double sampleInterval)
    : period_(period) {
  checkBand(band, integrations);
  const int n = gridCount(period, sampleInterval);
  // Bins on the band's edges count as inside (to rounding); the Nyquist bin cannot carry a sine.
  const int first = std::max(1, static_cast<int>(std::ceil(band.fLow * period - 1e-9)));
  const int last = static_cast<int>(std::floor(band.fHigh * period + 1e-9));
  if (2 * last >= n)
    throw std::invalid_argument("random signal: fHigh " + std::to_string(band.fHigh) +
                                " Hz is not below the grid's Nyquist frequency " +
                                std::to_string(0.5 * n / period) + " Hz");
  if (last < first)
    throw std::invalid_argument("random signal: the band holds no frequency k / period");
  bins_ = last - first + 1;

  RealFft fft(n);
  std::vector<std::complex<double>> valueBins(static_cast<size_t>(fft.binCount())),
      rateBins(valueBins.size());
  std::mt19937_64 random(band.seed);
  const double sigma = std::sqrt(band.level / period);  // N(0, level df) a coefficient
  for (int k = first; k <= last; ++k) {
    const double omega = kTwoPi * k / period;
    // d(t) = a cos(w t) + b sin(w t) = Re((a - i b) e^{iwt}); s's coefficient is over (i w)^n.
    const std::complex<double> ab = sigma * normalPair(random);
    const std::complex<double> derivative(ab.real(), -ab.imag());
    const std::complex<double> coefficient =
        derivative * std::pow(std::complex<double>(0.0, -1.0 / omega), integrations);
    const double expectedPower = band.level / period / std::pow(omega, 2.0 * integrations);
    realizedVariance_ += 0.5 * std::norm(coefficient);
    binVariance_ += expectedPower;
    varianceSpread_ += expectedPower * expectedPower;
    // The inverse transform sums X_k e^{+i...} and its conjugate: half the coefficient each.
    valueBins[static_cast<size_t>(k)] = 0.5 * coefficient;
    rateBins[static_cast<size_t>(k)] = 0.5 * std::complex<double>(0.0, omega) * coefficient;
  }
  varianceSpread_ = std::sqrt(varianceSpread_);
  const auto values = fft.inverse(valueBins);
  values_.assign(values.begin(), values.end());
  const auto rates = fft.inverse(rateBins);
  rates_.assign(rates.begin(), rates.end());
}

namespace {

// Where t falls on a periodic grid of n samples of step h: the sample before it and the
// fraction of the step beyond that sample.
struct GridPosition {
  size_t before, after;
  double fraction;
};
GridPosition gridPosition(double t, double h, size_t n) {
  const double steps = std::floor(t / h);
  const double fraction = t / h - steps;
  const double wrapped = std::fmod(steps, static_cast<double>(n));
  const auto before =
      static_cast<size_t>(wrapped < 0.0 ? wrapped + static_cast<double>(n) : wrapped) % n;
  return {before, (before + 1) % n, fraction};
}

}  // namespace

double RandomSignal::value(double t) const {
  const double h = sampleInterval();
  const auto [i, j, u] = gridPosition(t, h, values_.size());
  const double u2 = u * u, u3 = u2 * u;
  return (2.0 * u3 - 3.0 * u2 + 1.0) * values_[i] + (u3 - 2.0 * u2 + u) * h * rates_[i] +
         (3.0 * u2 - 2.0 * u3) * values_[j] + (u3 - u2) * h * rates_[j];
}

double RandomSignal::rate(double t) const {
  const double h = sampleInterval();
  const auto [i, j, u] = gridPosition(t, h, values_.size());
  const double u2 = u * u;
  return (6.0 * u2 - 6.0 * u) / h * values_[i] + (3.0 * u2 - 4.0 * u + 1.0) * rates_[i] +
         (6.0 * u - 6.0 * u2) / h * values_[j] + (3.0 * u2 - 2.0 * u) * rates_[j];
}

}  // namespace granudamp

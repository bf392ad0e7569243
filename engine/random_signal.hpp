#pragma once
// A Gaussian, band-limited random signal with a flat one-sided power spectral density, seeded
// and reproducible: the random drives (a base acceleration's PSD in m^2 s^-4 / Hz, whose
// displacement drives the structure; or a force's in N^2 / Hz).
//
// Synthesis. The signal is periodic over `period` T and holds the bins f_k = k / T (k >= 1)
// inside [fLow, fHigh]. Each bin's cosine and sine coefficients of the spectrum's quantity
// (the `integrations`-th derivative of s) are independent N(0, level df), df = 1 / T, so
// that its one-sided PSD is `level` in expectation; s's coefficients are those over
// (i 2 pi f_k)^integrations. Gaussian coefficients, not a random-phase multisine (fixed
// amplitudes, random phases): the multisine is Gaussian only as the bins grow in number,
// and its every realization has the nominal variance, where a Gaussian process's does not.
// Here s is exactly a stationary Gaussian process, so one realization's variance differs
// from the expected one by its chi-square spread (about 1 / sqrt(bins) relative, for a flat
// spectrum): realizedVariance() is that realization's, binVariance() its expectation,
// realizedVarianceSpread() the standard deviation between realizations.
//
// Samples. Values and rates on the grid t_j = j T / n (n = T / sampleInterval) come from two
// inverse real FFTs, the rate's spectrally exact (each bin times i 2 pi f_k); between
// samples s is the cubic Hermite of the two nearest samples' values and rates (C1), and
// `rate` is that cubic's derivative, so the two agree everywhere.
//
// Reproducibility. The normals come from std::mt19937_64 seeded with `seed` (its output is
// fixed by the standard) through Box-Muller written here (std::normal_distribution's
// algorithm is the library's choice), a pair a bin, cosine then sine, in increasing
// frequency: the same seed gives the same draws with every compiler and standard library;
// the last bits can still differ with the libm (log, cos, sin) and FFTW's codelets (real_fft.hpp).
#include <cstdint>
#include <span>
#include <vector>

namespace granudamp {

// The most samples a signal's table holds (two doubles each: 1 GiB).
inline constexpr double kMaxRandomSamples = 67108864.0;  // 2^26

struct RandomBand {
  double level = 0.0;              // one-sided PSD over the band (the spectrum's quantity^2 / Hz)
  double fLow = 0.0, fHigh = 0.0;  // Hz
  std::uint64_t seed = 1;
};

// The nominal variance of s: the integral of level / (2 pi f)^(2 integrations) over
// [fLow, fHigh] in closed form (integrations 0: level (fHigh - fLow); 2: level / (2 pi)^4
// (fLow^-3 - fHigh^-3) / 3). Throws std::invalid_argument for a band that is empty or, with
// integrations > 0, reaches 0 Hz.
double bandVariance(const RandomBand& band, int integrations);

class RandomSignal {
 public:
  // Throws std::invalid_argument unless period / sampleInterval is an integer n within
  // 1e-9 relative, fHigh is below the grid's Nyquist frequency n / (2 T), and the band
  // holds at least one bin.
  RandomSignal(const RandomBand& band, int integrations, double period, double sampleInterval);

  double value(double t) const;  // s(t), any t (wrapped into one period)
  double rate(double t) const;   // ds/dt(t), the derivative of value's Hermite cubic

  // The grid's step T / n (the caller's sampleInterval to 1e-9 relative).
  double sampleInterval() const { return period_ / static_cast<double>(values_.size()); }
  double period() const { return period_; }
  std::span<const double> samples() const { return values_; }     // s(t_j), j = 0 ... n-1
  std::span<const double> sampleRates() const { return rates_; }  // ds/dt(t_j)
  int binCount() const { return bins_; }

  // This realization's variance: the sum of its bins' powers |coefficient|^2 / 2 (also the
  // mean of the samples' squares over a period, by Parseval).
  double realizedVariance() const { return realizedVariance_; }
  // The expected variance over the bins the signal holds: the sum of level df /
  // (2 pi f_k)^(2 integrations); bandVariance(band, integrations) is its nominal-band limit.
  double binVariance() const { return binVariance_; }
  // The standard deviation of realizedVariance() between seeds: each bin's power is its
  // expected power times an exponential of mean 1 (a chi-square of 2 dof over 2).
  double realizedVarianceSpread() const { return varianceSpread_; }

 private:
  double period_;
  std::vector<double> values_, rates_;
  int bins_ = 0;
  double realizedVariance_ = 0.0, binVariance_ = 0.0, varianceSpread_ = 0.0;
};

}  // namespace granudamp

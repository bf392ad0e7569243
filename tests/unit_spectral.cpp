// Welch spectra on series whose spectra are known: a sinusoid, white noise, white noise
// through a first-order filter with and without noise on its output.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "scene_builders.hpp"
#include "spectral.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

// Standard normal white noise by Box-Muller on mt19937_64 (the same on every library).
std::vector<double> whiteNoise(size_t length, double sigma, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  const auto uniform = [&random] {
    return (static_cast<double>(random() >> 11) + 1.0) * 0x1.0p-53;
  };
  std::vector<double> x(length);
  for (size_t j = 0; j + 1 < length; j += 2) {
    const double radius = sigma * std::sqrt(-2.0 * std::log(uniform())),
                 angle = 2.0 * M_PI * uniform();
    x[j] = radius * std::cos(angle);
    x[j + 1] = radius * std::sin(angle);
  }
  return x;
}

TEST(Welch, SegmentsAndFrequenciesAsScipyCountsThem) {
  const std::vector<double> x = whiteNoise(5499, 1.0, 1);
  const Spectrum psd = welchPsd(x, 200.0, {.segmentLength = 1000});
  EXPECT_EQ(psd.segments, 9);  // (5499 - 500) / 500, the 499 left over fill no segment
  ASSERT_EQ(psd.frequency.size(), 501u);
  EXPECT_DOUBLE_EQ(psd.frequency[1], 0.2);
  EXPECT_DOUBLE_EQ(psd.frequency.back(), 100.0);
  EXPECT_EQ(welchPsd(x, 200.0, {.segmentLength = 1000, .overlap = 0.0}).segments, 5);
  EXPECT_THROW(welchPsd(x, 200.0, {.segmentLength = 5500}), std::invalid_argument);
  EXPECT_THROW(welchPsd(x, 200.0, {.segmentLength = 1000, .overlap = 1.0}), std::invalid_argument);
  EXPECT_THROW(welchTransfer(x, std::vector<double>(10), 200.0, {.segmentLength = 8}),
               std::invalid_argument);
}

std::vector<double> sinusoid(size_t length, double amplitude, double frequency, double fs) {
  std::vector<double> x(length);
  for (size_t j = 0; j < length; ++j)
    x[j] = amplitude * std::sin(2.0 * M_PI * frequency * static_cast<double>(j) / fs + 0.3) + 5.0;
  return x;
}

TEST(Welch, ASinusoidsPowerLiesAtItsFrequency) {
  FloatingPointTraps traps;
  const double fs = 1000.0, amplitude = 0.7;
  const int length = 512;
  const double bin = fs / length;
  // On a bin: whole periods in every segment, so the mean (5) is removed exactly and the
  // window's power over the line's three bins is Parseval's, A^2 / 2 to rounding.
  const Spectrum centred =
      welchPsd(sinusoid(20000, amplitude, 60 * bin, fs), fs, {.segmentLength = length});
  EXPECT_EQ(
      std::max_element(centred.density.begin(), centred.density.end()) - centred.density.begin(),
      60);
  EXPECT_NEAR(std::pow(spectrumBandRms(centred, 57 * bin, 63 * bin), 2), amplitude * amplitude / 2,
              1e-12);
  EXPECT_LT(spectrumBandRms(centred, 0.0, 55 * bin), 1e-6 * amplitude);
  // Between bins, a Hann line's power still lies within two bins of it.
  const Spectrum between =
      welchPsd(sinusoid(20000, amplitude, 80.4 * bin, fs), fs, {.segmentLength = length});
  EXPECT_NEAR(std::pow(spectrumBandRms(between, 77 * bin, 84 * bin), 2), amplitude * amplitude / 2,
              0.01 * amplitude * amplitude / 2);
}

TEST(Welch, WhiteNoiseIsFlatAtTwiceItsVarianceOverFs) {
  FloatingPointTraps traps;
  const double fs = 400.0, sigma = 0.3, level = 2.0 * sigma * sigma / fs;
  int inside = 0, bins = 0;
  double sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Spectrum psd = welchPsd(whiteNoise(1 << 17, sigma, seed), fs, {.segmentLength = 256});
    ASSERT_EQ(psd.segments, 1023);
    EXPECT_NEAR(spectrumBandRms(psd, 0.0, fs / 2), sigma, 0.01 * sigma);
    for (size_t k = 1; k + 1 < psd.density.size(); ++k) {
      inside += psdInterval(psd.density[k], psd.segments, 0.95).contains(level);
      sum += psd.density[k];
      ++bins;
    }
  }
  // 508 bins, each at about 1,940 dof (a relative standard deviation of 3%): their mean is
  // the level to 0.3%, and 95% of them hold it in their interval (give or take 1% binomially,
  // more for neighbouring bins' correlation). An interval at K dof would hold it 99.3% of the
  // time; one at 2 K dof 94.3%, too near to tell here.
  EXPECT_NEAR(sum / bins, level, 0.01 * level);
  EXPECT_NEAR(static_cast<double>(inside) / bins, 0.95, 0.03);
}

TEST(Welch, DegreesOfFreedomOfHalfOverlappingHannSegments) {
  EXPECT_DOUBLE_EQ(welchDegreesOfFreedom(1), 2.0);
  EXPECT_NEAR(welchDegreesOfFreedom(1000) / 1000, 36.0 / 19.0, 1e-4);
  const Interval one = psdInterval(3.0, 1, 0.95);  // chi^2 of 2 dof: -2 log(1 - p)
  EXPECT_NEAR(one.low, 2.0 * 3.0 / (-2.0 * std::log(0.025)), 1e-9);
  EXPECT_NEAR(one.high, 2.0 * 3.0 / (-2.0 * std::log(0.975)), 1e-9);
  EXPECT_EQ(one.value, 3.0);
}

// y_n = a y_{n-1} + (1 - a) x_n and its frequency response (1 - a) / (1 - a e^{-i w / fs}).
std::vector<double> firstOrderFilter(const std::vector<double>& x, double a) {
  std::vector<double> y(x.size());
  double previous = 0.0;
  for (size_t j = 0; j < x.size(); ++j) previous = y[j] = a * previous + (1.0 - a) * x[j];
  return y;
}
std::complex<double> firstOrderResponse(double f, double fs, double a) {
  return (1.0 - a) / (1.0 - a * std::exp(std::complex<double>(0.0, -2.0 * M_PI * f / fs)));
}

TEST(WelchTransfer, RecoversAFirstOrderFilter) {
  FloatingPointTraps traps;
  const double fs = 1000.0, a = 0.8;
  const std::vector<double> u = whiteNoise(1 << 18, 1.0, 7);
  const TransferEstimate estimate =
      welchTransfer(u, firstOrderFilter(u, a), fs, {.segmentLength = 1024});
  for (size_t k = 1; k + 1 < estimate.frequency.size(); ++k) {
    const std::complex<double> h = firstOrderResponse(estimate.frequency[k], fs, a);
    // Within 1%: the window leaves out some of the response to the input before a segment
    // (the filter's memory, 1 / (1 - a) = 5 samples, against 1024): 0.3% here.
    ASSERT_NEAR(std::abs(estimate.h1[k]) / std::abs(h), 1.0, 0.01)
        << estimate.frequency[k] << " Hz";
    ASSERT_NEAR(std::arg(estimate.h1[k] / h), 0.0, 0.01) << estimate.frequency[k] << " Hz";
    ASSERT_GT(estimate.coherence[k], 0.99) << estimate.frequency[k] << " Hz";
  }
}

TEST(WelchTransfer, NoiseOnTheOutputLowersTheCoherenceAndLeavesH1Unbiased) {
  FloatingPointTraps traps;
  const double fs = 1000.0, a = 0.8, noise = 0.15;
  const std::vector<double> u = whiteNoise(1 << 18, 1.0, 8);
  std::vector<double> x = firstOrderFilter(u, a);
  const std::vector<double> n = whiteNoise(x.size(), noise, 9);
  for (size_t j = 0; j < x.size(); ++j) x[j] += n[j];
  const TransferEstimate estimate = welchTransfer(u, x, fs, {.segmentLength = 1024});
  // In bands of 32 bins: the mean of H1 / H against 1 and the mean coherence against
  // |H|^2 / (|H|^2 + noise^2) (white input and noise over the same band). Over them all, the
  // scatter of |H1| / |H| against Bendat and Piersol's random error (256 correlated bins:
  // five seeds gave 0.94 to 1.07).
  double scatter = 0.0, error = 0.0;
  for (size_t first = 8; first + 32 < estimate.frequency.size(); first += 64) {
    std::complex<double> ratio = 0.0;
    double coherence = 0.0, predicted = 0.0;
    for (size_t k = first; k < first + 32; ++k) {
      const std::complex<double> h = firstOrderResponse(estimate.frequency[k], fs, a);
      ratio += estimate.h1[k] / h / 32.0;
      coherence += estimate.coherence[k] / 32.0;
      predicted += std::norm(h) / (std::norm(h) + noise * noise) / 32.0;
      scatter += std::pow(std::abs(estimate.h1[k]) / std::abs(h) - 1.0, 2);
      error += std::pow(transferMagnitudeError(estimate.coherence[k], estimate.segments), 2);
    }
    const double f = estimate.frequency[first];
    EXPECT_NEAR(std::abs(ratio), 1.0, 0.02) << f << " Hz";
    EXPECT_NEAR(std::arg(ratio), 0.0, 0.02) << f << " Hz";
    EXPECT_NEAR(coherence, predicted, 0.015) << f << " Hz";
  }
  EXPECT_NEAR(std::sqrt(scatter / error), 1.0, 0.15);
}

}  // namespace
}  // namespace granudamp

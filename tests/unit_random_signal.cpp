// The random drive's signal: its samples and interpolation, its variance against the closed
// forms, its spectrum through Welch, its Gaussianity and its reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "random_signal.hpp"
#include "scene_builders.hpp"
#include "spectral.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

double meanSquare(std::span<const double> x) {
  double sum = 0.0;
  for (const double v : x) sum += v * v;
  return sum / static_cast<double>(x.size());
}

TEST(RandomSignal, RejectsAGridThatIsNotWholeAndABandPastNyquist) {
  const RandomBand band{.level = 1.0, .fLow = 10.0, .fHigh = 100.0, .seed = 3};
  EXPECT_NO_THROW(RandomSignal(band, 0, 1.0, 1e-3));
  EXPECT_THROW(RandomSignal(band, 0, 1.0, 1.0 / 999.5), std::invalid_argument);
  EXPECT_THROW(RandomSignal(band, 0, 1.0, 1.0 / 200.0), std::invalid_argument);  // Nyquist 100 Hz
  EXPECT_THROW(RandomSignal({.level = 1.0, .fLow = 0.0, .fHigh = 100.0}, 2, 1.0, 1e-3),
               std::invalid_argument);
  EXPECT_THROW(RandomSignal({.level = 1.0, .fLow = 10.2, .fHigh = 10.8}, 0, 1.0, 1e-3),
               std::invalid_argument);
}

TEST(RandomSignal, BandVarianceClosedForms) {
  const RandomBand band{.level = 0.02, .fLow = 5.0, .fHigh = 50.0};
  EXPECT_DOUBLE_EQ(bandVariance(band, 0), 0.02 * 45.0);
  EXPECT_NEAR(bandVariance(band, 2),
              0.02 / std::pow(2 * M_PI, 4) * (std::pow(5.0, -3) - std::pow(50.0, -3)) / 3,
              1e-15 * bandVariance(band, 2));
  EXPECT_NEAR(bandVariance(band, 1), 0.02 / std::pow(2 * M_PI, 2) * (1 / 5.0 - 1 / 50.0), 1e-15);
}

TEST(RandomSignal, InterpolatesItsSamplesWithTheirRates) {
  FloatingPointTraps traps;
  const double h = 1e-3;
  const RandomSignal s({.level = 4.0, .fLow = 20.0, .fHigh = 80.0, .seed = 11}, 0, 2.0, h);
  const auto samples = s.samples();
  const auto rates = s.sampleRates();
  ASSERT_EQ(samples.size(), 2000u);
  const double rms = std::sqrt(meanSquare(samples)), rateRms = std::sqrt(meanSquare(rates));
  for (size_t j = 0; j < samples.size(); j += 37) {
    const double t = static_cast<double>(j) * h;
    EXPECT_NEAR(s.value(t), samples[j], 1e-12 * rms);
    EXPECT_NEAR(s.rate(t), rates[j], 1e-9 * rateRms);
    // Periodic, before 0 too.
    EXPECT_NEAR(s.value(t + 3 * s.period()), samples[j], 1e-10 * rms);
    EXPECT_NEAR(s.value(t - 2 * s.period()), samples[j], 1e-10 * rms);
    // Between samples the rate is the value's derivative (central differences, O(e^2)).
    const double between = t + 0.37 * h, e = 1e-6 * h;
    EXPECT_NEAR(s.rate(between), (s.value(between + e) - s.value(between - e)) / (2 * e),
                1e-6 * rateRms);
  }
}

TEST(RandomSignal, RatesAreSpectrallyExactDerivatives) {
  FloatingPointTraps traps;
  // The same seed draws the same coefficients for the spectrum's quantity, so the signal
  // integrated once more is an antiderivative of the one integrated less: its rate is that one.
  const RandomBand band{.level = 1.0, .fLow = 3.0, .fHigh = 200.0, .seed = 5};
  const RandomSignal s0(band, 0, 1.0, 1e-3), s1(band, 1, 1.0, 1e-3), s2(band, 2, 1.0, 1e-3);
  const double rms0 = std::sqrt(meanSquare(s0.samples())),
               rms1 = std::sqrt(meanSquare(s1.samples()));
  for (size_t j = 0; j < s0.samples().size(); ++j) {
    ASSERT_NEAR(s1.sampleRates()[j], s0.samples()[j], 1e-12 * rms0);
    ASSERT_NEAR(s2.sampleRates()[j], s1.samples()[j], 1e-12 * rms1);
  }
}

TEST(RandomSignal, ItsVarianceIsItsBinsPowerAndNearTheBands) {
  FloatingPointTraps traps;
  for (const int integrations : {0, 2}) {
    const RandomBand band{.level = 0.5, .fLow = 5.0, .fHigh = 60.0, .seed = 21};
    const RandomSignal s(band, integrations, 20.0, 1e-3);
    EXPECT_EQ(s.binCount(), 1101);
    EXPECT_NEAR(meanSquare(s.samples()), s.realizedVariance(), 1e-9 * s.realizedVariance());
    EXPECT_NEAR(s.realizedVariance(), s.binVariance(), 4 * s.realizedVarianceSpread());
    // The bins' sum is the band's integral by the rectangle rule on both edges: a flat
    // spectrum's is one bin (df = 0.05 Hz) wider; an integrated one's within a few df / fLow.
    EXPECT_NEAR(s.binVariance(), bandVariance(band, integrations), 0.03 * s.binVariance());
  }
  const RandomSignal flat({.level = 0.5, .fLow = 5.0, .fHigh = 60.0}, 0, 20.0, 1e-3);
  EXPECT_NEAR(flat.binVariance(), 0.5 * 55.05, 1e-12 * flat.binVariance());
  EXPECT_NEAR(flat.realizedVarianceSpread() / flat.binVariance(), 1 / std::sqrt(1101.0), 1e-12);
}

TEST(RandomSignal, RealizationsVaryAsAGaussianProcesssDo) {
  FloatingPointTraps traps;
  // Eight bins of flat spectrum: a realization's variance over its expectation is a chi-square
  // of 16 dof over 16 (mean 1, standard deviation 1 / sqrt(8) = 0.354), where a multisine's is
  // always 1. Over 400 seeds the mean is known to 0.018 and the standard deviation to 4%.
  double sum = 0.0, sumSquares = 0.0;
  const int seeds = 400;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RandomSignal s(
        {.level = 1.0, .fLow = 1.0, .fHigh = 8.0, .seed = static_cast<std::uint64_t>(seed)}, 0, 1.0,
        1.0 / 64);
    const double ratio = s.realizedVariance() / s.binVariance();
    sum += ratio;
    sumSquares += ratio * ratio;
  }
  const double mean = sum / seeds, spread = std::sqrt(sumSquares / seeds - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.07);
  EXPECT_NEAR(spread, 1 / std::sqrt(8.0), 0.05);
}

TEST(RandomSignal, ItsSpectrumIsFlatOverTheBandAndNilOutside) {
  FloatingPointTraps traps;
  const double fs = 1024.0, level = 3e-3;
  const RandomSignal s({.level = level, .fLow = 100.0, .fHigh = 300.0, .seed = 2}, 0, 256.0,
                       1 / fs);
  const Spectrum psd = welchPsd(s.samples(), fs, {.segmentLength = 1024});
  // Outside the band only the window's leakage, but at 0 and 1 Hz: a segment's mean removed
  // before the window leaves a Hann-shaped line at 0 Hz (scipy's detrend does the same).
  int inside = 0, bins = 0;
  double sum = 0.0;
  for (size_t k = 0; k < psd.frequency.size(); ++k) {
    const double f = psd.frequency[k];
    if (f >= 103.0 && f <= 297.0) {
      inside += psdInterval(psd.density[k], psd.segments).contains(level);
      sum += psd.density[k];
      ++bins;
    } else if ((f > 2.0 && f < 80.0) || f > 320.0) {
      ASSERT_LT(psd.density[k], 1e-6 * level) << f << " Hz";
    }
  }
  // 195 bins of about 970 dof each (4.5% relative): the mean within 2% (the realization's
  // own bins' spread included), 95% of the intervals holding the level, give or take 1.6%
  // binomially and more for neighbouring bins' correlation.
  EXPECT_NEAR(sum / bins, level, 0.02 * level);
  EXPECT_NEAR(static_cast<double>(inside) / bins, 0.95, 0.04) << bins << " bins";
  EXPECT_NEAR(std::pow(spectrumBandRms(psd, 0.0, fs / 2), 2), s.realizedVariance(),
              0.01 * s.realizedVariance());
}

TEST(RandomSignal, AnIntegratedSignalsSpectrumTimesOmegaToTheFourIsFlat) {
  FloatingPointTraps traps;
  const double fs = 1024.0, level = 0.2;
  const RandomSignal s({.level = level, .fLow = 5.0, .fHigh = 50.0, .seed = 4}, 2, 256.0, 1 / fs);
  const Spectrum psd = welchPsd(s.samples(), fs, {.segmentLength = 1024});
  int inside = 0, bins = 0;
  double sum = 0.0;
  for (size_t k = 0; k < psd.frequency.size(); ++k) {
    const double f = psd.frequency[k];
    if (f >= 8.0 && f <= 47.0) {
      const double acceleration = psd.density[k] * std::pow(2 * M_PI * f, 4);
      inside += psdInterval(acceleration, psd.segments).contains(level);
      sum += acceleration;
      ++bins;
    }
  }
  // 40 bins: their mean within 3% (the lowest ones read a few per cent high: the window
  // averages s's PSD, convex as f^-4, over a bin or two), most of them inside their interval.
  EXPECT_NEAR(sum / bins, level, 0.03 * level);
  EXPECT_GE(static_cast<double>(inside) / bins, 0.85) << bins << " bins";
}

TEST(RandomSignal, IsGaussianAndReproducible) {
  FloatingPointTraps traps;
  const RandomBand band{.level = 1.0, .fLow = 50.0, .fHigh = 250.0, .seed = 9};
  const RandomSignal s(band, 0, 200.0, 1e-3);
  const double variance = meanSquare(s.samples());
  double fourth = 0.0;
  for (const double v : s.samples()) fourth += v * v * v * v;
  // 40,000 independent bin pairs: the kurtosis's standard error is about sqrt(24 / 80,000).
  EXPECT_NEAR(fourth / static_cast<double>(s.samples().size()) / (variance * variance), 3.0, 0.1);

  const RandomSignal same(band, 0, 200.0, 1e-3);
  EXPECT_EQ(std::memcmp(same.samples().data(), s.samples().data(), s.samples().size_bytes()), 0);
  EXPECT_EQ(
      std::memcmp(same.sampleRates().data(), s.sampleRates().data(), s.sampleRates().size_bytes()),
      0);
  RandomBand other = band;
  other.seed = 10;
  const RandomSignal different(other, 0, 200.0, 1e-3);
  EXPECT_NE(different.samples()[0], s.samples()[0]);
  EXPECT_NE(different.realizedVariance(), s.realizedVariance());
}

}  // namespace
}  // namespace granudamp

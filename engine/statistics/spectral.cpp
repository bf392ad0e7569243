#include "spectral.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "distributions.hpp"
#include "real_fft.hpp"

namespace granudamp {

namespace {

// The segments of a series and their windowed, mean-removed transforms.
class WelchSegments {
 public:
  WelchSegments(size_t seriesLength, double fs, const WelchSettings& settings)
      : fft_(checkedLength(seriesLength, fs, settings)) {
    const int length = settings.segmentLength;
    step_ = length - static_cast<int>(settings.overlap * length);
    count_ = static_cast<int>((static_cast<long long>(seriesLength) - length) / step_ + 1);
    window_.resize(static_cast<size_t>(length));
    for (int j = 0; j < length; ++j)
      window_[static_cast<size_t>(j)] = 0.5 - 0.5 * std::cos(2.0 * M_PI * j / length);
    const double windowPower =
        std::inner_product(window_.begin(), window_.end(), window_.begin(), 0.0);
    scale_ = 1.0 / (fs * windowPower * count_);
    for (int k = 0; k < fft_.binCount(); ++k) frequency_.push_back(k * fs / length);
  }

  int count() const { return count_; }
  const std::vector<double>& frequency() const { return frequency_; }

  // The transform of segment `index` of x, into `out`.
  void transform(std::span<const double> x, int index, std::vector<std::complex<double>>& out) {
    const auto segment =
        x.subspan(static_cast<size_t>(index) * static_cast<size_t>(step_), window_.size());
    const double mean =
        std::accumulate(segment.begin(), segment.end(), 0.0) / static_cast<double>(segment.size());
    tapered_.resize(segment.size());
    for (size_t j = 0; j < segment.size(); ++j) tapered_[j] = (segment[j] - mean) * window_[j];
    const auto spectrum = fft_.forward(tapered_);
    out.assign(spectrum.begin(), spectrum.end());
  }

  // The factor from a bin's summed conj(A) B over the segments to its one-sided density:
  // doubled but at 0 Hz and, for an even length, the Nyquist bin (which have no mirror).
  double densityScale(size_t bin) const {
    const bool unpaired = bin == 0 || 2 * bin == window_.size();
    return unpaired ? scale_ : 2.0 * scale_;
  }

 private:
  static int checkedLength(size_t seriesLength, double fs, const WelchSettings& settings) {
    const int length = settings.segmentLength;
    if (length < 2 || static_cast<size_t>(length) > seriesLength || !(fs > 0.0) ||
        !(settings.overlap >= 0.0 && settings.overlap < 1.0))
      throw std::invalid_argument("Welch spectrum: segment length " + std::to_string(length) +
                                  " must be in [2, " + std::to_string(seriesLength) +
                                  "], overlap " + std::to_string(settings.overlap) +
                                  " in [0, 1), fs " + std::to_string(fs) + " > 0");
    return length;
  }

  RealFft fft_;
  int step_ = 0, count_ = 0;
  double scale_ = 0.0;
  std::vector<double> window_, tapered_, frequency_;
};

}  // namespace

Spectrum welchPsd(std::span<const double> x, double fs, const WelchSettings& settings) {
  WelchSegments segments(x.size(), fs, settings);
  Spectrum result{segments.frequency(), std::vector<double>(segments.frequency().size(), 0.0),
                  segments.count()};
  std::vector<std::complex<double>> bins;
  for (int s = 0; s < segments.count(); ++s) {
    segments.transform(x, s, bins);
    for (size_t k = 0; k < bins.size(); ++k) result.density[k] += std::norm(bins[k]);
  }
  for (size_t k = 0; k < result.density.size(); ++k) result.density[k] *= segments.densityScale(k);
  return result;
}

TransferEstimate welchTransfer(std::span<const double> input, std::span<const double> output,
                               double fs, const WelchSettings& settings) {
  if (input.size() != output.size())
    throw std::invalid_argument("Welch transfer: input and output lengths differ");
  WelchSegments segments(input.size(), fs, settings);
  const size_t binCount = segments.frequency().size();
  TransferEstimate result;
  result.frequency = segments.frequency();
  result.segments = segments.count();
  result.inputPsd.assign(binCount, 0.0);
  result.outputPsd.assign(binCount, 0.0);
  result.crossPsd.assign(binCount, 0.0);
  std::vector<std::complex<double>> u, x;
  for (int s = 0; s < segments.count(); ++s) {
    segments.transform(input, s, u);
    segments.transform(output, s, x);
    for (size_t k = 0; k < binCount; ++k) {
      result.inputPsd[k] += std::norm(u[k]);
      result.outputPsd[k] += std::norm(x[k]);
      result.crossPsd[k] += std::conj(u[k]) * x[k];
    }
  }
  result.h1.assign(binCount, 0.0);
  result.coherence.assign(binCount, 0.0);
  for (size_t k = 0; k < binCount; ++k) {
    const double scale = segments.densityScale(k);
    result.inputPsd[k] *= scale;
    result.outputPsd[k] *= scale;
    result.crossPsd[k] *= scale;
    if (result.inputPsd[k] > 0.0) result.h1[k] = result.crossPsd[k] / result.inputPsd[k];
    const double powers = result.inputPsd[k] * result.outputPsd[k];
    if (powers > 0.0) result.coherence[k] = std::norm(result.crossPsd[k]) / powers;
  }
  return result;
}

double spectrumBandRms(const Spectrum& spectrum, double fLow, double fHigh) {
  double integral = 0.0;
  for (size_t k = 1; k < spectrum.frequency.size(); ++k) {
    const double f0 = spectrum.frequency[k - 1], f1 = spectrum.frequency[k];
    if (f0 >= fLow && f1 <= fHigh)
      integral += 0.5 * (f1 - f0) * (spectrum.density[k - 1] + spectrum.density[k]);
  }
  return std::sqrt(integral);
}

double welchDegreesOfFreedom(int segments) {
  const double k = segments;
  return 36.0 * k * k / (19.0 * k - 1.0);
}

Interval psdInterval(double density, int segments, double confidence) {
  const double nu = welchDegreesOfFreedom(segments);
  return Interval{density, nu * density / chiSquareQuantile(0.5 * (1.0 + confidence), nu),
                  nu * density / chiSquareQuantile(0.5 * (1.0 - confidence), nu), confidence, nu};
}

double transferMagnitudeError(double coherence, int segments) {
  const double averages = 0.5 * welchDegreesOfFreedom(segments);
  return std::sqrt((1.0 - coherence) / coherence) / std::sqrt(2.0 * averages);
}

}  // namespace granudamp

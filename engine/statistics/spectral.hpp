#pragma once
// Spectra of equally sampled series by Welch's averaged periodograms, as
// scipy.signal.welch and csd compute them with their defaults: segments of segmentLength
// samples overlapping by floor(overlap segmentLength) (the last samples that fill no whole
// segment are left out), each segment's mean removed, a periodic Hann window, the
// one-sided density (every bin but 0 Hz and the Nyquist frequency doubled, so that the
// integral of the PSD over frequency is the variance), the segments' plain mean.
#include <complex>
#include <span>
#include <vector>

#include "interval.hpp"

namespace granudamp {

struct WelchSettings {
  int segmentLength = 0;  // samples a segment; the bins are fs / segmentLength apart
  double overlap = 0.5;   // the fraction of a segment shared with the next, in [0, 1)
};

struct Spectrum {
  std::vector<double> frequency;  // Hz, k fs / segmentLength, k = 0 ... segmentLength / 2
  std::vector<double> density;    // one-sided PSD (the series' unit^2 / Hz)
  int segments = 0;
};

// Throws std::invalid_argument for a segment length under 2 or longer than the series, an
// overlap outside [0, 1), fs <= 0.
Spectrum welchPsd(std::span<const double> x, double fs, const WelchSettings& settings);

// The linear system from `input` u to `output` x (the same length and sampling).
struct TransferEstimate {
  std::vector<double> frequency;
  std::vector<double> inputPsd, outputPsd;     // S_uu, S_xx
  std::vector<std::complex<double>> crossPsd;  // S_ux, the segments' conj(U) X
  // H1 = S_ux / S_uu: x over u, unbiased by noise on the output (not by noise on the input).
  std::vector<std::complex<double>> h1;
  std::vector<double> coherence;  // |S_ux|^2 / (S_uu S_xx), in [0, 1]
  int segments = 0;
};
// h1 and coherence are 0 where S_uu (or S_xx) is 0. At 0 Hz the segments' means are removed,
// so the first bin is noise.
TransferEstimate welchTransfer(std::span<const double> input, std::span<const double> output,
                               double fs, const WelchSettings& settings);

// The r.m.s. of the part of a spectrum inside [fLow, fHigh]: the square root of the density's
// trapezoid integral over the bins inside (0 with fewer than two). A band at least two bins
// wider than a line on each side holds all of a Hann-windowed line's power.
double spectrumBandRms(const Spectrum& spectrum, double fLow, double fHigh);

// The equivalent degrees of freedom of a Welch PSD value from `segments` Hann-windowed
// segments overlapping by half, for a Gaussian series: 2 K / (1 + 2 (1 - 1/K) rho^2) with
// rho = 1/6, the correlation of neighbouring half-overlapping Hann segments' periodograms'
// windows (sum of w_j w_{j+L/2} over sum of w_j^2), the others not overlapping: 36 K^2 /
// (19 K - 1), about 1.89 K, 2 for one segment, where K independent segments would give 2 K
// (Welch 1967; Percival and Walden 1993, the WOSA estimator's equivalent dof).
double welchDegreesOfFreedom(int segments);

// The interval of the true PSD from an estimate `density` of `segments` segments: the
// estimate is PSD chi^2_nu / nu (nu = welchDegreesOfFreedom), so the interval is
// [nu density / chi^2_nu((1+c)/2), nu density / chi^2_nu((1-c)/2)]. Its dof is nu, a
// chi-square's: not a t's as standardError() reads it.
Interval psdInterval(double density, int segments, double confidence = kConfidence);

// The normalized random error (standard deviation over the value) of |H1| at a bin of
// coherence gamma^2 from `segments` segments: sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d))
// (Bendat and Piersol, Random Data, the random error of a gain factor), with n_d the number of
// independent averages that gives the overlapping segments' dof, welchDegreesOfFreedom / 2.
double transferMagnitudeError(double coherence, int segments);

}  // namespace granudamp

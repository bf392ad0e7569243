#pragma once
// Real discrete Fourier transforms of one length through FFTW, for the random drives'
// synthesis (random_signal) and the spectra of series (statistics/spectral).
//
// Determinism: plans are made with FFTW_ESTIMATE, which picks the algorithm from the length
// and the buffers' alignment alone (FFTW_MEASURE times candidates, so its choice, and the
// bits, can change from run to run). The buffers are FFTW's own (fftw_malloc), aligned for
// its widest SIMD codelets: a std::vector's storage is aligned by chance, and an alignment
// that varies would vary the plan. The bits can still differ between CPUs (SIMD codelets)
// and FFTW versions.
#include <complex>
#include <span>

struct fftw_plan_s;  // FFTW's plan, kept out of the header (FFTW is the engine's private
                     // dependency)

namespace granudamp {

class RealFft {
 public:
  explicit RealFft(int length);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int length() const { return length_; }
  int binCount() const { return length_ / 2 + 1; }

  // X_k = sum_j x_j exp(-2 pi i j k / n), k = 0 ... n/2 (unnormalized). The span stays valid
  // until the next transform.
  std::span<const std::complex<double>> forward(std::span<const double> x);
  // x_j = sum over the whole Hermitian spectrum of X_k exp(+2 pi i j k / n): the real series
  // whose forward transform is `spectrum` (k = 0 ... n/2), times n. The imaginary parts of
  // X_0 and, for an even n, X_{n/2} are ignored.
  std::span<const double> inverse(std::span<const std::complex<double>> spectrum);

 private:
  int length_;
  double* real_;
  std::complex<double>* complex_;
  fftw_plan_s* forward_;
  fftw_plan_s* inverse_;
};

}  // namespace granudamp

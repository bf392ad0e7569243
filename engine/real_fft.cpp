#include "real_fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>

namespace granudamp {

namespace {

// FFTW's planner is not thread-safe (executing a plan is): every plan is made and destroyed
// under this lock.
std::mutex& plannerMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

RealFft::RealFft(int length) : length_(length) {
  if (length < 2) throw std::invalid_argument("RealFft: length " + std::to_string(length) + " < 2");
  real_ = fftw_alloc_real(static_cast<size_t>(length));
  complex_ =
      reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(static_cast<size_t>(binCount())));
  auto* complexBuffer = reinterpret_cast<fftw_complex*>(complex_);
  const std::lock_guard lock(plannerMutex());
  forward_ = fftw_plan_dft_r2c_1d(length, real_, complexBuffer, FFTW_ESTIMATE);
  inverse_ = fftw_plan_dft_c2r_1d(length, complexBuffer, real_, FFTW_ESTIMATE);
}

RealFft::~RealFft() {
  {
    const std::lock_guard lock(plannerMutex());
    fftw_destroy_plan(forward_);
    fftw_destroy_plan(inverse_);
  }
  fftw_free(real_);
  fftw_free(complex_);
}

std::span<const std::complex<double>> RealFft::forward(std::span<const double> x) {
  if (static_cast<int>(x.size()) != length_)
    throw std::invalid_argument("RealFft::forward: wrong length");
  std::copy(x.begin(), x.end(), real_);
  fftw_execute(forward_);
  return {complex_, static_cast<size_t>(binCount())};
}

std::span<const double> RealFft::inverse(std::span<const std::complex<double>> spectrum) {
  if (static_cast<int>(spectrum.size()) != binCount())
    throw std::invalid_argument("RealFft::inverse: wrong length");
  // The c2r transform overwrites its input: it works on the copy.
  std::copy(spectrum.begin(), spectrum.end(), complex_);
  fftw_execute(inverse_);
  return {real_, static_cast<size_t>(length_)};
}

}  // namespace granudamp

#include "drive_signal.hpp"

#include "random_signal.hpp"

namespace granudamp {

// The synthesis grid: 32 samples a period of the band's top or more (cubic Hermite between
// them is then exact to about 4e-6 of the amplitude there), a power of two over the period.
double synthesisInterval(double period, double fHigh) {
  double samples = 1.0;
  while (samples < 32.0 * fHigh * period) samples *= 2.0;
  return period / samples;
}

double randomSignalPeriod(double excitedTime) {
  double period = 1.0;
  while (period < excitedTime) period *= 2.0;
  return period;
}

DriveSignal::DriveSignal(std::shared_ptr<const RandomSignal> random) : random_(std::move(random)) {}

double DriveSignal::randomAt(double t) const { return random_->value(t); }
double DriveSignal::randomRate(double t) const { return random_->rate(t); }

DriveSignal driveSignal(const Excitation& excitation) {
  const bool force = excitation.mode == ExcitationMode::Force;
  if (excitation.mode == ExcitationMode::Free) return {};
  if (excitation.signal == SignalKind::Harmonic) {
    return {force ? excitation.forceAmplitude : excitation.amplitude,
            2.0 * M_PI * excitation.frequency};
  }
  const RandomDrive& r = excitation.random;
  return DriveSignal(std::make_shared<const RandomSignal>(
      RandomBand{r.level, r.fLow, r.fHigh, r.seed}, randomIntegrations(excitation.mode), r.period,
      synthesisInterval(r.period, r.fHigh)));
}

}  // namespace granudamp

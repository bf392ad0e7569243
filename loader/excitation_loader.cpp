#include "excitation_loader.hpp"

#include <cmath>
#include <string>

#include "case_schema.hpp"
#include "drive_signal.hpp"
#include "number_format.hpp"
#include "random_signal.hpp"

namespace granudamp {

namespace {

constexpr const char* kAccelerationPsd = "excitation.random.acceleration_psd";
constexpr const char* kForcePsd = "excitation.random.force_psd";

// Keys the mode has no use for, given in the document: each named with the reason.
void refuseUnused(const nlohmann::json& document, const Excitation& e, Validator& v) {
  const auto given = [&](const char* path) { return findPath(document, path) != nullptr; };
  const bool force = e.mode == ExcitationMode::Force;
  if (!force && given("excitation.force_amplitude")) {
    v.fail("excitation.force_amplitude",
           "is the amplitude of a force drive (N); this is a " +
               nameOf(kExcitationModes, e.mode) + " drive (excitation.mode)");
  }
  if (force && given("excitation.amplitude")) {
    v.fail("excitation.amplitude",
           "is a length (m), the amplitude of a base or prescribed motion; a force drive's "
           "amplitude is excitation.force_amplitude (N)");
  }
  const bool random = e.signal == SignalKind::Random;
  for (const char* path : {kAccelerationPsd, kForcePsd, "excitation.random.f_low",
                           "excitation.random.f_high", "excitation.random.seed",
                           "excitation.random.segment"}) {
    if (!random && given(path)) {
      v.fail(path, "belongs to a random drive; excitation.signal is harmonic");
    }
  }
  if (random && force && given(kAccelerationPsd)) {
    v.fail(kAccelerationPsd, "is a motion's PSD; a force drive's is excitation.random.force_psd");
  }
  if (random && !force && given(kForcePsd)) {
    v.fail(kForcePsd, "is a force's PSD; a " + nameOf(kExcitationModes, e.mode) +
                          " drive's is excitation.random.acceleration_psd");
  }
  if (e.mode != ExcitationMode::Free) {
    for (const char* path : {"primary.initial_displacement", "primary.initial_velocity"}) {
      if (given(path)) v.fail(path, "sets where a free decay starts; excitation.mode is not free");
    }
  }
}

void readRandom(const CaseReader& r, Excitation& e, Validator& v) {
  RandomDrive& d = e.random;
  const char* level = e.mode == ExcitationMode::Force ? kForcePsd : kAccelerationPsd;
  for (const char* path : {level, "excitation.random.f_low", "excitation.random.f_high"}) {
    if (!r.has(path)) v.fail(path, "required by a random drive (excitation.signal random)");
  }
  if (!r.has(level) || !r.has("excitation.random.f_low") || !r.has("excitation.random.f_high")) {
    return;
  }
  d.level = r.number(level);
  d.fLow = r.number("excitation.random.f_low");
  d.fHigh = r.number("excitation.random.f_high");
  if (d.fHigh <= d.fLow) {
    v.fail("excitation.random.f_high", "must be above f_low (" + formatValue(d.fLow) +
                                           " Hz), got " + formatValue(d.fHigh));
  }
  d.seed = r.has("excitation.random.seed") ? r.get("excitation.random.seed").get<std::uint64_t>()
                                           : 1;
  d.period = randomSignalPeriod(r.number("time.duration"));
  d.segment = r.has("excitation.random.segment") ? r.number("excitation.random.segment")
                                                 : r.number("time.window") / 8.0;
}

}  // namespace

void readExcitation(const nlohmann::json& document, const CaseReader& r, Scene& s, Validator& v) {
  Excitation& e = s.excitation;
  e.mode = valueNamed(kExcitationModes, r.get("excitation.mode").get<std::string>());
  e.direction = valueNamed(kDriveDirections, r.get("excitation.direction").get<std::string>());
  e.signal = valueNamed(kSignalKinds, r.get("excitation.signal").get<std::string>());
  e.amplitude = r.number("excitation.amplitude");
  e.frequency = r.number("excitation.frequency");
  refuseUnused(document, e, v);
  if (e.mode == ExcitationMode::Free && e.signal == SignalKind::Random) {
    v.fail("excitation.signal", "a free decay has no drive signal; use harmonic (the default)");
  }
  if (e.mode == ExcitationMode::Force && e.signal == SignalKind::Harmonic) {
    if (r.has("excitation.force_amplitude")) {
      e.forceAmplitude = r.number("excitation.force_amplitude");
    } else {
      v.fail("excitation.force_amplitude", "required by a harmonic force drive (N)");
    }
  }
  if (e.signal == SignalKind::Random && e.mode != ExcitationMode::Free) readRandom(r, e, v);
  if (e.mode == ExcitationMode::Free) {
    s.primary.initialDisplacement =
        r.has("primary.initial_displacement") ? r.number("primary.initial_displacement") : 0.0;
    s.primary.initialVelocity =
        r.has("primary.initial_velocity") ? r.number("primary.initial_velocity") : 0.0;
    if (s.primary.initialDisplacement == 0.0 && s.primary.initialVelocity == 0.0) {
      v.fail("primary.initial_displacement",
             "required by a free decay (excitation.mode free): released from rest at its "
             "equilibrium, the primary would not move");
    }
  }
}

namespace {

void checkRandomBand(const LoadedCase& out, Validator& v) {
  const RandomDrive& d = out.scene.excitation.random;
  const double interval = out.output.seriesInterval;
  if (interval <= 0.0) {
    v.fail("output.timeseries.interval",
           "a random drive's spectra are of the time series: it cannot be false");
  } else if (d.fHigh > 0.5 / interval) {
    v.fail("excitation.random.f_high",
           "must be at most the time series' Nyquist frequency " + formatValue(0.5 / interval) +
               " Hz (output.timeseries.interval " + formatValue(interval) + " s), got " +
               formatValue(d.fHigh));
  }
  if (d.fLow > 0.0 && d.fLow < 1.0 / d.segment) {
    v.fail("excitation.random.f_low",
           "must be at least the spectra's resolution 1 / excitation.random.segment = " +
               formatValue(1.0 / d.segment) + " Hz, got " + formatValue(d.fLow));
  }
  if (d.period / synthesisInterval(d.period, d.fHigh) > kMaxRandomSamples) {
    v.fail("excitation.random.f_high",
           "with time.duration " + formatValue(out.scene.time.duration) +
               " s the signal's table would exceed " + formatValue(kMaxRandomSamples) +
               " samples (32 a period of f_high over " + formatValue(d.period) +
               " s); lower f_high or the duration, got " + formatValue(d.fHigh));
  }
  if (d.segment > out.scene.time.window / 2.0) {
    v.fail("excitation.random.segment",
           "must fit twice in time.window (" + formatValue(out.scene.time.window) +
               " s) for an average, got " + formatValue(d.segment));
  }
}

// A vertical drive throws the bed up from the floor: the bed, loosely packed (a random loose
// packing's fraction, 0.55), must settle with at least a particle's diameter of room under
// the ceiling, or the drive only shakes a packed box (the placement lattice fills 0.53 at
// most, so a cavity the lattice can fill still fails this).
void checkVerticalBed(const LoadedCase& out, Validator& v) {
  const Scene& s = out.scene;
  constexpr double kLoosePacking = 0.55;
  double volume = 0.0;
  for (const Species& sp : s.species) volume += sp.count * 4.0 / 3.0 * M_PI * std::pow(sp.radius, 3);
  const double bedHeight = volume / kLoosePacking / (s.cavity.length * s.cavity.width);
  const double room = 2.0 * s.species.front().radius;
  if (bedHeight + room > s.cavity.height) {
    v.fail("cavity.height",
           "a vertical drive needs the bed to settle with a particle's diameter of room under "
           "the ceiling: " +
               std::to_string(s.species.front().count) + " particles pack to about " +
               formatValue(bedHeight) + " m, the cavity is " + formatValue(s.cavity.height) +
               " m high");
  }
}

}  // namespace

void checkExcitation(const LoadedCase& out, Validator& v) {
  if (out.scene.excitation.signal == SignalKind::Random &&
      out.scene.excitation.random.fHigh > 0.0) {
    checkRandomBand(out, v);
  }
  if (out.scene.excitation.direction == DriveDirection::Vertical) checkVerticalBed(out, v);
}

}  // namespace granudamp

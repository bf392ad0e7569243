#include "drive_report.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "case_schema.hpp"
#include "drive_signal.hpp"
#include "file_io.hpp"
#include "plot.hpp"
#include "random_signal.hpp"
#include "structure_response.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

json numberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

const char* decayEndName(DecayEnd end) {
  switch (end) {
    case DecayEnd::BelowFloor: return "below_floor";
    case DecayEnd::ErraticCycle: return "erratic_cycle";
    case DecayEnd::Running: break;
  }
  return "run_ended";
}

// What a random drive's spectra relate: input and response, with their units.
struct SpectraQuantities {
  const char* input;
  const char* inputUnit;
  const char* response;
  const char* responseUnit;
};
SpectraQuantities spectraQuantities(const Excitation& e) {
  switch (e.mode) {
    case ExcitationMode::Force: return {"force F", "N", "x", "m"};
    case ExcitationMode::Prescribed: return {"cavity X", "m", "bed force on the cavity", "N"};
    default: return {"support u", "m", "x", "m"};
  }
}

// The run's transfer function, phase in degrees.
double phaseDegrees(std::complex<double> h) { return std::arg(h) * 180.0 / M_PI; }

void writeDecayCsv(const DecayAnalysis& d, const std::string& dir) {
  std::ostringstream out;
  out.precision(9);
  out << "peak,t,amplitude,ratio_amplitude,equivalent_damping_ratio,damped_frequency,"
         "bed_relative_speed,cavity_velocity_amplitude\n";
  for (std::size_t i = 0; i < d.peakTime.size(); ++i) {
    out << i << ',' << d.peakTime[i] << ',' << d.peakAmplitude[i];
    if (i < d.ratioAmplitude.size()) {
      out << ',' << d.ratioAmplitude[i] << ',' << d.equivalentDampingRatio[i] << ','
          << d.dampedFrequency[i] << ',' << d.cycleRelativeSpeed[i] << ','
          << d.cycleVelocityAmplitude[i];
    } else {
      out << ",,,,,";
    }
    out << '\n';
  }
  writeFileAtomically((std::filesystem::path(dir) / "decay.csv").string(), out.str());
}

void plotDecay(const DecayAnalysis& d, const LoadedCase& loaded, const std::string& dir) {
  PlotSpec spec;
  spec.title = "Free decay: equivalent damping ratio against amplitude";
  spec.xLabel = "amplitude (mm)";
  spec.yLabel = "equivalent damping ratio zeta";
  PlotSeries damped{"with the bed (log decrement, cycle by cycle)", {}, {}};
  damped.pointsOnly = true;
  for (std::size_t i = 0; i < d.ratioAmplitude.size(); ++i) {
    damped.x.push_back(d.ratioAmplitude[i] * 1e3);
    damped.y.push_back(d.equivalentDampingRatio[i]);
  }
  const PrimarySystem& p = loaded.scene.primary;
  const double bare = p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
  spec.series.push_back(damped);
  if (!damped.x.empty()) {
    const auto [lo, hi] = std::minmax_element(damped.x.begin(), damped.x.end());
    PlotSeries level{"bare primary c / 2 sqrt(kM)", {*lo, *hi}, {bare, bare}};
    level.lineOnly = level.dashed = true;
    spec.series.push_back(level);
  }
  if (std::isfinite(d.stickAmplitude)) {
    spec.note = "the bed moves with the cavity below " + formatValue(d.stickAmplitude * 1e3, 3) +
                " mm";
  }
  fitRanges(spec);
  if (spec.xMax <= spec.xMin) spec.xMax = spec.xMin + 1.0;
  renderPlot(spec, dir, "decay");
}

void writeSpectraCsv(const TransferEstimate& s, const std::string& dir) {
  std::ostringstream out;
  out.precision(9);
  // What input and response are, and their units, is result.json's "random" (a plain CSV).
  out << "f,input_psd,response_psd,response_psd_ci_low,response_psd_ci_high,h1_magnitude,"
         "h1_phase_deg,h1_magnitude_error,coherence\n";
  for (std::size_t k = 0; k < s.frequency.size(); ++k) {
    const Interval ci = psdInterval(s.outputPsd[k], s.segments);
    out << s.frequency[k] << ',' << s.inputPsd[k] << ',' << s.outputPsd[k] << ',' << ci.low
        << ',' << ci.high << ',' << std::abs(s.h1[k]) << ',' << phaseDegrees(s.h1[k]) << ','
        << std::abs(s.h1[k]) * transferMagnitudeError(s.coherence[k], s.segments) << ','
        << s.coherence[k] << '\n';
  }
  writeFileAtomically((std::filesystem::path(dir) / "spectra.csv").string(), out.str());
}

// Two panels as two PNGs: the response's PSD, and |H1| (log axes over the band).
// |x / u| or |x / F| of the bare primary: the transfer the bed changes (none for a prescribed
// cavity, whose response is the bed's force).
PlotSeries bareTransferSeries(const Excitation& e, const PrimarySystem& primary) {
  PlotSeries bare{"bare primary, closed form", {}, {}};
  bare.lineOnly = bare.dashed = true;
  if (e.mode == ExcitationMode::Prescribed) return bare;
  for (int k = 0; k <= 200; ++k) {
    const double f = e.random.fLow + (e.random.fHigh - e.random.fLow) * k / 200.0;
    bare.x.push_back(f);
    bare.y.push_back(std::abs(bareTransfer(primary, e.mode, f)));
  }
  return bare;
}

void plotSpectra(const TransferEstimate& s, const SpectraQuantities& q, const LoadedCase& loaded,
                 const std::string& dir) {
  const RandomDrive& band = loaded.scene.excitation.random;
  PlotSeries psd{std::string(q.response) + " PSD (" + q.responseUnit + "^2/Hz)", {}, {}};
  PlotSeries gain{std::string("|H1| = |") + q.response + " / " + q.input + "| (" +
                      q.responseUnit + "/" + q.inputUnit + ")",
                  {}, {}};
  psd.lineOnly = gain.lineOnly = true;
  for (std::size_t k = 0; k < s.frequency.size(); ++k) {
    const double f = s.frequency[k];
    if (f < band.fLow || f > band.fHigh || s.outputPsd[k] <= 0.0) continue;
    psd.x.push_back(f);
    psd.y.push_back(s.outputPsd[k]);
    gain.x.push_back(f);
    gain.y.push_back(std::abs(s.h1[k]));
  }
  for (auto [series, stem, title] :
       {std::tuple{&psd, "spectra", "Response PSD over the band (Welch)"},
        std::tuple{&gain, "transfer", "Transfer function H1 = S_ux / S_uu over the band"}}) {
    PlotSpec spec;
    spec.title = title;
    spec.xLabel = "frequency (Hz)";
    spec.yLabel = series->label;
    spec.series.push_back(*series);
    if (series == &gain) {
      PlotSeries bare = bareTransferSeries(loaded.scene.excitation, loaded.scene.primary);
      if (!bare.x.empty()) spec.series.push_back(std::move(bare));
    }
    spec.yLog = true;
    spec.xMin = band.fLow;
    spec.xMax = band.fHigh;
    if (series->y.empty()) continue;
    double lo = INFINITY, hi = 0.0;
    for (const PlotSeries& drawn : spec.series) {
      for (const double y : drawn.y) lo = std::min(lo, y), hi = std::max(hi, y);
    }
    spec.yMin = lo / 2.0;
    spec.yMax = hi * 2.0;
    renderPlot(spec, dir, stem);
  }
}

}  // namespace

json decayJson(const RunResult& r, const LoadedCase& loaded) {
  if (!r.decay) return nullptr;
  const DecayAnalysis& d = *r.decay;
  const PrimarySystem& p = loaded.scene.primary;
  const double released = 0.5 * p.stiffness * p.initialDisplacement * p.initialDisplacement +
                          0.5 * p.mass * p.initialVelocity * p.initialVelocity;
  const double bed = r.ledger.normalDamping + r.ledger.friction;
  return json{{"t", d.peakTime},
              {"amplitude", d.peakAmplitude},
              {"ratio_amplitude", d.ratioAmplitude},
              {"equivalent_damping_ratio", d.equivalentDampingRatio},
              {"damped_frequency", d.dampedFrequency},
              {"bare_damping_ratio", p.damping / (2.0 * std::sqrt(p.stiffness * p.mass))},
              {"stick_amplitude", numberOrNull(d.stickAmplitude)},
              {"released_energy", released},
              {"bed_dissipated", bed},
              {"bed_dissipated_fraction", released > 0.0 ? bed / released : 0.0},
              {"primary_dissipated", r.ledger.primaryDamping},
              {"end", decayEndName(d.end)}};
}

json randomJson(const RunResult& r, const LoadedCase& loaded) {
  const Excitation& e = loaded.scene.excitation;
  if (e.signal != SignalKind::Random || e.mode == ExcitationMode::Free) return nullptr;
  const SpectraQuantities q = spectraQuantities(e);
  const RandomBand band{e.random.level, e.random.fLow, e.random.fHigh, e.random.seed};
  json out{{"input", q.input},
           {"input_unit", q.inputUnit},
           {"response", q.response},
           {"response_unit", q.responseUnit},
           {"band", {e.random.fLow, e.random.fHigh}},
           {"level", e.random.level},
           {"input_rms", r.inputRms},
           {"nominal_input_rms", std::sqrt(bandVariance(band, randomIntegrations(e.mode)))},
           {"signal_period", e.random.period},
           {"sample_interval", r.spectraInterval},
           {"segment", e.random.segment},
           {"resolution", 1.0 / e.random.segment},
           {"spectra", "one-sided PSDs (unit^2/Hz) by Welch: Hann segments of `segment` s "
                       "overlapping by half; H1 = S_ux / S_uu (response over input)"}};
  if (r.spectra) {
    out["segments"] = r.spectra->segments;
    out["spectra_file"] = "spectra.csv";
  }
  return out;
}

void writeDriveFiles(const RunResult& r, const LoadedCase& loaded, const std::string& dir) {
  if (r.decay) writeDecayCsv(*r.decay, dir);
  const Excitation& e = loaded.scene.excitation;
  if (r.spectra) writeSpectraCsv(*r.spectra, dir);
  if (r.decay) plotDecay(*r.decay, loaded, dir);
  if (r.spectra) plotSpectra(*r.spectra, spectraQuantities(e), loaded, dir);
}

}  // namespace granudamp

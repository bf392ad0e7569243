#include "structure_response.hpp"

#include <cmath>

namespace granudamp {

double rigidShare(const PrimarySystem& p) {
  double carried = 0.0;
  for (int i = 0; i < modeCount(p); ++i) carried += mode(p, i).shape * mode(p, i).participation;
  return 1.0 - carried;
}

namespace {

std::complex<double> dynamicStiffness(const StructureMode& m, double w) {
  return {m.stiffness - m.mass * w * w, m.damping * w};
}

// The drive's modal force on mode m (complex amplitude).
std::complex<double> modalDrive(const StructureMode& m, const Excitation& e, double w) {
  return e.mode == ExcitationMode::Force
             ? std::complex<double>(m.participation * e.forceAmplitude, 0.0)
             : m.participation * e.amplitude * std::complex<double>(m.stiffness, m.damping * w);
}

double baseAmplitude(const Excitation& e) { return e.mode == ExcitationMode::Force ? 0.0 : e.amplitude; }

}  // namespace

std::complex<double> cavityReceptance(const PrimarySystem& structure, double frequency) {
  const double w = 2.0 * M_PI * frequency;
  std::complex<double> g = 0.0;
  for (int i = 0; i < modeCount(structure); ++i) {
    const StructureMode& m = mode(structure, i);
    g += m.shape * m.shape / dynamicStiffness(m, w);
  }
  return g;
}

std::complex<double> bareCavityResponse(const PrimarySystem& structure,
                                        const Excitation& excitation) {
  const double w = 2.0 * M_PI * excitation.frequency;
  std::complex<double> x = rigidShare(structure) * baseAmplitude(excitation);
  for (int i = 0; i < modeCount(structure); ++i) {
    const StructureMode& m = mode(structure, i);
    x += m.shape * modalDrive(m, excitation, w) / dynamicStiffness(m, w);
  }
  return x;
}

std::complex<double> bareTransfer(const PrimarySystem& structure, ExcitationMode mode,
                                  double frequency) {
  Excitation unit;
  unit.mode = mode;
  unit.amplitude = unit.forceAmplitude = 1.0;
  unit.frequency = frequency;
  return bareCavityResponse(structure, unit);
}

StructureHarmonic structureResponse(const PrimarySystem& structure, const Excitation& excitation,
                                    std::complex<double> bedImpedance) {
  const double w = 2.0 * M_PI * excitation.frequency;
  StructureHarmonic out;
  out.cavity = bareCavityResponse(structure, excitation) /
               (1.0 - cavityReceptance(structure, excitation.frequency) * bedImpedance);
  for (int i = 0; i < modeCount(structure); ++i) {
    const StructureMode& m = mode(structure, i);
    out.modes.push_back((modalDrive(m, excitation, w) + m.shape * bedImpedance * out.cavity) /
                        dynamicStiffness(m, w));
  }
  return out;
}

}  // namespace granudamp

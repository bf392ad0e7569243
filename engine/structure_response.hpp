#pragma once
// The structure's linear steady state under a harmonic drive, in complex amplitudes
// (x = Im(X e^{iwt})): the bare structure's closed form, and the structure with a bed that
// acts on the cavity as F_bed = Z X, where Z = m_eff w^2 - i w c_eff (a bed moving with the
// cavity: Z = m_bed w^2; a characterized damper: its effective mass and damping).
#include <complex>
#include <vector>

#include "scene.hpp"

namespace granudamp {

// X per unit force on the cavity at f: sum over modes of phi^2 / (k - m w^2 + i w c).
std::complex<double> cavityReceptance(const PrimarySystem& structure, double frequency);

// X of the empty cavity under the excitation's harmonic base (amplitude a) or force (F0)
// drive at its frequency.
std::complex<double> bareCavityResponse(const PrimarySystem& structure,
                                        const Excitation& excitation);

// X per unit drive of the bare structure at f: per m of a base drive's u, per N of a force
// (eq. (1)'s bareResponse and receptance for one mode).
std::complex<double> bareTransfer(const PrimarySystem& structure, ExcitationMode mode,
                                  double frequency);

struct StructureHarmonic {
  std::complex<double> cavity;               // X
  std::vector<std::complex<double>> modes;   // Q of each mode, in order
};
// With the bed's impedance Z: X = X0 / (1 - G Z) (X0 the bare cavity's, G its receptance),
// each mode Q = (its drive + phi Z X) / (k - m w^2 + i w c).
StructureHarmonic structureResponse(const PrimarySystem& structure, const Excitation& excitation,
                                    std::complex<double> bedImpedance);

}  // namespace granudamp

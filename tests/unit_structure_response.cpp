// structure_response's closed forms: one mode is eq. (1)'s bareResponse and receptance
// (steady_state.hpp), a bed moving with the cavity (Z = m_bed w^2) is the mass added to it,
// and two modes with that bed are the 2 x 2 system of the modes and the bed's mass solved here.
#include <gtest/gtest.h>

#include <complex>

#include "scene_builders.hpp"
#include "steady_state.hpp"
#include "structure_response.hpp"

namespace granudamp {
namespace {

using cplx = std::complex<double>;

double relativeError(cplx got, cplx want) { return std::abs(got - want) / std::abs(want); }

Excitation harmonicDrive(ExcitationMode mode, double frequency) {
  Excitation e;
  e.mode = mode;
  e.frequency = frequency;
  e.amplitude = 1.0e-3;
  e.forceAmplitude = 0.7;
  return e;
}

class OneModeClosedForm : public ::testing::TestWithParam<double> {};

TEST_P(OneModeClosedForm, IsTheBarePrimarysAndTheRigidSystems) {
  const double f = GetParam(), w = 2.0 * M_PI * f, bed = 0.027;
  const PrimarySystem p;  // Table 1's
  const Excitation base = harmonicDrive(ExcitationMode::Base, f);
  const Excitation force = harmonicDrive(ExcitationMode::Force, f);
  EXPECT_LT(relativeError(bareCavityResponse(p, base), base.amplitude * bareResponse(p, f)),
            1e-12);
  EXPECT_LT(relativeError(bareCavityResponse(p, force),
                          force.forceAmplitude * receptance(p, f)),
            1e-12);
  EXPECT_LT(relativeError(cavityReceptance(p, f), receptance(p, f)), 1e-12);
  PrimarySystem rigid = p;
  rigid.mass += bed;
  const StructureHarmonic loaded = structureResponse(p, base, bed * w * w);
  EXPECT_LT(relativeError(loaded.cavity, base.amplitude * bareResponse(rigid, f)), 1e-12);
  EXPECT_LT(relativeError(loaded.modes.at(0), loaded.cavity), 1e-12);
  EXPECT_LT(relativeError(structureResponse(p, force, bed * w * w).cavity,
                          force.forceAmplitude * receptance(rigid, f)),
            1e-12);
}

INSTANTIATE_TEST_SUITE_P(Frequencies, OneModeClosedForm, ::testing::Values(5.0, 11.77, 20.0));

// The bed a mass m_b on the cavity, F_bed = -m_b X'', X = r u + sum phi_j q_j: per mode
//   (k_i - m_i w^2 + i w c_i) Q_i - m_b w^2 phi_i sum_j phi_j Q_j = D_i + m_b w^2 phi_i r a
// (D_i the drive's modal force), solved by Cramer's rule.
TEST(TwoModeClosedForm, RigidBedIsTheModesWithTheBedsMass) {
  const PrimarySystem p = testing::cantileverModes();
  const double bed = 0.027, r = rigidShare(p);
  for (const ExcitationMode mode : {ExcitationMode::Base, ExcitationMode::Force}) {
    for (const double f : {8.0, 11.0844, 30.0, 69.4645}) {
      const Excitation e = harmonicDrive(mode, f);
      const double w = 2.0 * M_PI * f, a = mode == ExcitationMode::Base ? e.amplitude : 0.0;
      cplx m[2][2], rhs[2];
      for (int i = 0; i < 2; ++i) {
        const StructureMode& si = granudamp::mode(p, i);
        const cplx drive = mode == ExcitationMode::Force
                               ? cplx(si.participation * e.forceAmplitude, 0.0)
                               : si.participation * a * cplx(si.stiffness, si.damping * w);
        rhs[i] = drive + bed * w * w * si.shape * r * a;
        for (int j = 0; j < 2; ++j) {
          m[i][j] = -bed * w * w * si.shape * granudamp::mode(p, j).shape;
        }
        m[i][i] += cplx(si.stiffness - si.mass * w * w, si.damping * w);
      }
      const cplx det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
      const cplx q0 = (rhs[0] * m[1][1] - m[0][1] * rhs[1]) / det;
      const cplx q1 = (m[0][0] * rhs[1] - m[1][0] * rhs[0]) / det;
      const cplx x = r * a + p.shape * q0 + p.moreModes[0].shape * q1;
      const StructureHarmonic h = structureResponse(p, e, bed * w * w);
      EXPECT_LT(relativeError(h.cavity, x), 1e-12) << f;
      EXPECT_LT(relativeError(h.modes.at(0), q0), 1e-12) << f;
      EXPECT_LT(relativeError(h.modes.at(1), q1), 1e-12) << f;
    }
  }
}

}  // namespace
}  // namespace granudamp

// A structure of several modes (docs/structures.md) against its closed form: the bare
// cantilever of cases/cantilever_two_modes.json under a harmonic base drive and a harmonic
// force, run from rest until the free vibration has died out; the cavity's X and each mode's q
// against structure_response's amplitudes and phases, and the closed-form start.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "phasor_projection.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"
#include "steady_state.hpp"
#include "structure_response.hpp"

namespace granudamp {
namespace {

using testing::FloatingPointTraps;

struct ModalDrive {
  ExcitationMode mode;
  double frequency;  // Hz
  double step;       // s
};

// zeta = 0.02 in both modes: the free vibration decays as e^(-zeta w1 t), 1e-5 of its start
// after 8 s at f1 = 11.08 Hz. Verlet's frequency error (w dt)^2 / 24 is 2e-7 at mode 2 (69.5
// Hz) in 5 us steps; the dampers' half-step lag (verify_drives' FreeDecay) stiffens mode i by
// c_i dt w^2 / 2, which at its resonance turns the response by w dt / 2 whatever zeta: 1.7e-4
// at mode 1 in 5 us steps, 1.1e-3 at mode 2, so 2 us steps there (4.4e-4). Measured: X and
// the resonant mode 1.74e-4 and 4.38e-4 off at the resonances, under 6e-5 elsewhere.
Scene bareModalScene(const ModalDrive& d) {
  Scene scene;
  scene.species.clear();
  scene.primary = testing::cantileverModes(0.02);
  scene.excitation.mode = d.mode;
  scene.excitation.frequency = d.frequency;
  scene.excitation.amplitude = 1.0e-3;
  scene.excitation.forceAmplitude = 0.5;
  scene.time.step = d.step;
  scene.time.settle = 0.0;
  scene.time.duration = 10.0;
  scene.time.window = 2.0;
  return scene;
}

class BareModes : public ::testing::TestWithParam<ModalDrive> {};

TEST_P(BareModes, CavityAndModesAreTheClosedForm) {
  FloatingPointTraps traps;
  const Scene scene = bareModalScene(GetParam());
  const double omega = 2.0 * M_PI * scene.excitation.frequency;
  const StructureHarmonic expected = structureResponse(scene.primary, scene.excitation, 0.0);
  const double windowStart =
      scene.time.duration - measurementWindow(scene).periods / scene.excitation.frequency;
  testing::PhasorProjection x(omega), q0(omega), q1(omega);
  const SeriesRecorder series{1, [&](const World& world) {
                                const double t = world.driveTime();
                                if (t <= windowStart + 0.5 * scene.time.step) return;
                                x.add(t, world.cavityPosition());
                                q0.add(t, world.primary().modePosition[0]);
                                q1.add(t, world.primary().modePosition[1]);
                              }};
  const RunResult r = runSimulation(scene, nullptr, &series);
  const auto near = [](std::complex<double> got, std::complex<double> want) {
    return std::abs(got / want - 1.0);
  };
  EXPECT_LT(near(x.phasor(), expected.cavity), 1e-3) << x.phasor() << " " << expected.cavity;
  EXPECT_LT(near(q0.phasor(), expected.modes[0]), 1e-3) << q0.phasor() << " " << expected.modes[0];
  EXPECT_LT(near(q1.phasor(), expected.modes[1]), 1e-3) << q1.phasor() << " " << expected.modes[1];
  EXPECT_LT(r.balance.relativeError, 1e-10);
  EXPECT_EQ(bareCavityResponse(scene.primary, scene.excitation), expected.cavity);

  // Started on the closed form (bareSteadyStateStart of several modes).
  SteadyStateSettings settings;
  settings.maxTime = 2.0;
  const SteadyRun steady = runSteadyState(scene, settings);
  EXPECT_NEAR(steady.run.rmsDisplacement / (std::abs(expected.cavity) / std::sqrt(2.0)), 1.0,
              1e-3);
}

// Below mode 1, at it, between the modes (base and force) and at mode 2.
INSTANTIATE_TEST_SUITE_P(
    Drives, BareModes,
    ::testing::Values(ModalDrive{ExcitationMode::Base, 8.0, 5.0e-6},
                      ModalDrive{ExcitationMode::Base, 11.0844, 5.0e-6},
                      ModalDrive{ExcitationMode::Base, 30.0, 5.0e-6},
                      ModalDrive{ExcitationMode::Force, 11.0844, 5.0e-6},
                      ModalDrive{ExcitationMode::Force, 69.4645, 2.0e-6}),
    [](const ::testing::TestParamInfo<ModalDrive>& param) {
      return std::string(param.param.mode == ExcitationMode::Force ? "Force" : "Base") +
             std::to_string(static_cast<int>(std::lround(param.param.frequency * 100))) + "cHz";
    });

}  // namespace
}  // namespace granudamp

// engine/steady_state's run (runSteadyState): the bare primary's closed-form start, the rigid
// start against a start from rest, the resonance time, and continuing from a steady state.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "scene_builders.hpp"
#include "steady_state.hpp"
#include "steady_state_criterion.hpp"

namespace granudamp {
namespace {

using testing::criterion;

// The engine: a damper without particles starts on the closed-form steady state of eq. (1)
// and so is periodic from its first blocks, at the closed-form amplitude.
TEST(SteadyStateRun, BarePrimaryStartsOnItsSteadyState) {
  for (const double f : {9.0, 11.5, 11.77, 14.0}) {
    Scene scene = testing::table1Scene(0);
    scene.excitation.frequency = f;
    SteadyStateSettings settings = criterion();
    settings.precision = 1e-4;
    const SteadyRun run = runSteadyState(scene, settings);
    const PrimarySystem& p = scene.primary;
    const double w = 2.0 * M_PI * f;
    const double amplitude = scene.excitation.amplitude *
                             std::abs(std::complex<double>(p.stiffness, p.damping * w) /
                                      std::complex<double>(p.stiffness - p.mass * w * w,
                                                           p.damping * w));
    EXPECT_TRUE(run.converged) << f;
    // The integrator's steady state differs from the closed form in the last digits: near
    // resonance MSER sees that tiny transient decay (35 blocks at 11.77 Hz), elsewhere it
    // stops at 10 or 15 blocks.
    EXPECT_LE(run.blockRms.size(), 40u) << f;
    EXPECT_LT(run.run.rmsInterval.rms.relativeHalfWidth(), 1e-4) << f;
    EXPECT_NEAR(run.run.rmsDisplacement / (amplitude / std::sqrt(2.0)), 1.0, 1e-4) << f;
    EXPECT_LT(run.run.balance.relativeError, 1e-6) << f;
  }
}

// Below resonance the bed moves with the cavity: started on the rigid system's closed-form
// steady state (primary plus bed mass) the response is steady from its first blocks; started
// from rest it carries the primary's free vibration, which decays over 2M/c = 5 s.
Scene rigidScene() {
  Scene scene = testing::table1Scene(60);
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.2;
  scene.excitation.frequency = 9.0;
  return scene;
}

SteadyStateSettings rigidSettings() {
  SteadyStateSettings settings;
  settings.blocks = 10;
  settings.precision = 0.01;
  settings.maxTime = 4.0;
  return settings;
}

TEST(SteadyStateRun, RigidStartCutsTheTransient) {
  const Scene scene = rigidScene();
  ASSERT_TRUE(startsOnRigidSteadyState(scene));
  const SteadyRun rigid = runSteadyState(scene, rigidSettings());
  SteadyStateSettings fromRest = rigidSettings();
  fromRest.rigidStart = false;
  const SteadyRun rest = runSteadyState(scene, fromRest);
  EXPECT_TRUE(rigid.rigidStart);
  EXPECT_FALSE(rest.rigidStart);
  // From rest the free vibration is still there after 4 s; on the rigid steady state the
  // run is precise to 1% after 3.3 s, a 1.1 s transient deleted (the bed is not quite rigid:
  // it slides and rearranges as the cavity starts to move).
  ASSERT_TRUE(rigid.converged);
  EXPECT_FALSE(rest.converged);
  EXPECT_LT(rigid.warmupTime, 1.5);
  EXPECT_LT(rigid.excitedTime, rest.excitedTime);
  // Both measure the same steady state.
  EXPECT_LE(rest.run.rmsInterval.rms.low, rigid.run.rmsInterval.rms.high);
  EXPECT_GE(rest.run.rmsInterval.rms.high, rigid.run.rmsInterval.rms.low);
  EXPECT_LT(rigid.run.balance.relativeError, 1e-3);
  EXPECT_EQ(rigid.run.particlesOutside, 0);
}

// A base drive that does not start on the rigid steady state (near resonance; here from
// rest, with a damper heavy enough for the run to settle at once) is first judged once it has
// run its resonance time, and never on its band; a rigid start is held back by nothing.
TEST(SteadyStateRun, NearResonanceAStartRunsItsResonanceTime) {
  Scene scene = rigidScene();
  scene.primary.damping = 5.0;  // 2M/c = 0.12 s
  SteadyStateSettings settings = rigidSettings();
  settings.precision = 0.5;  // any interval will do
  settings.maxTime = 6.0;
  settings.rigidStart = false;
  const SteadyRun free = runSteadyState(scene, settings);
  ASSERT_TRUE(free.converged);
  settings.resonanceTime = free.excitedTime + 0.5;
  const SteadyRun held = runSteadyState(scene, settings);
  ASSERT_TRUE(held.converged);
  EXPECT_GE(held.excitedTime, settings.resonanceTime);
  EXPECT_FALSE(held.run.rmsInterval.band);
  settings.rigidStart = true;
  const SteadyRun rigid = runSteadyState(scene, settings);
  EXPECT_TRUE(rigid.rigidStart);
  EXPECT_LT(rigid.excitedTime, settings.resonanceTime);
}

TEST(SteadyStateRun, ContinuingFromASteadyStateNeedsNoSettling) {
  const Scene scene = rigidScene();
  const SteadyRun fresh = runSteadyState(scene, rigidSettings());
  ASSERT_TRUE(fresh.converged);
  const ContinuationState handed =
      ContinuationState::fromBytes(fresh.end.toBytes());  // through the file format
  const SteadyRun continued = runSteadyState(scene, rigidSettings(), &handed);
  EXPECT_TRUE(continued.converged);
  EXPECT_EQ(continued.run.settleSteps, 0);
  EXPECT_LE(continued.run.rmsInterval.rms.low, fresh.run.rmsInterval.rms.high);
  EXPECT_GE(continued.run.rmsInterval.rms.high, fresh.run.rmsInterval.rms.low);
  EXPECT_EQ(continued.run.particlesOutside, 0);
  EXPECT_LT(continued.run.balance.relativeError, 1e-3);
}

// A chain's next point starts its primary on the rigid steady state at its own frequency; the
// particles keep their velocities relative to the cavity: v - V_end + V_start. The kinetic
// energy the run starts with says so (its shadow term, -dt^2 |F|^2 / 8m, is 6e-6 of it here).
TEST(SteadyStateRun, ContinuedBedKeepsItsVelocityRelativeToTheCavity) {
  const Scene first = rigidScene();
  SteadyStateSettings brief = rigidSettings();
  brief.maxTime = 0.5;
  const SteadyRun before = runSteadyState(first, brief);
  Scene next = first;
  next.excitation.frequency = 8.0;
  ASSERT_TRUE(startsOnRigidSteadyState(next));
  const double startVelocity = rigidSteadyStateStart(next).velocity;
  ASSERT_GT(std::abs(startVelocity - before.end.cavityVelocity), 0.01);  // a real shift
  const SteadyRun after = runSteadyState(next, brief, &before.end);
  const double mass = sphereMass(first.species[0]);
  double expected = 0.0;
  const std::vector<double>& v = before.end.velocity;
  for (std::size_t i = 0; i < v.size(); i += 3) {
    const double vx = v[i] - before.end.cavityVelocity + startVelocity;
    expected += 0.5 * mass * (vx * vx + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]);
  }
  EXPECT_NEAR(after.run.initialEnergy.translational / expected, 1.0, 1e-4);
}

// A structure of two modes (the cantilever's) with a bed below its first resonance: the run
// starts every mode on the rigid system's steady state (the bed a mass on the cavity), hands
// the modes' q and q' on in its end state, and a continued point starts them there. The spring
// energy the run starts with, sum 1/2 k q^2 (u(0) = 0), says where they started.
TEST(SteadyStateRun, SeveralModesStartOnTheRigidStateAndContinue) {
  Scene scene = testing::table1Scene(30);
  scene.primary = testing::cantileverModes();
  scene.excitation.frequency = 8.0;
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.1;
  ASSERT_TRUE(startsOnRigidSteadyState(scene));
  const auto springEnergy = [&scene](const auto& q) {
    double e = 0.0;
    for (int i = 0; i < modeCount(scene.primary); ++i) {
      e += 0.5 * mode(scene.primary, i).stiffness * q[i] * q[i];
    }
    return e;
  };
  SteadyStateSettings brief = rigidSettings();
  brief.maxTime = 0.5;
  const SteadyRun first = runSteadyState(scene, brief);
  EXPECT_TRUE(first.rigidStart);
  EXPECT_NEAR(first.run.initialEnergy.primarySpring /
                  springEnergy(rigidSteadyStateStart(scene).modes.position),
              1.0, 1e-12);
  EXPECT_LT(first.run.balance.relativeError, 1e-3);
  const ContinuationState handed = ContinuationState::fromBytes(first.end.toBytes());
  ASSERT_EQ(handed.modePosition.size(), 2u);
  ASSERT_EQ(handed.modeVelocity.size(), 2u);
  brief.rigidStart = false;
  const SteadyRun next = runSteadyState(scene, brief, &handed);
  EXPECT_EQ(next.run.settleSteps, 0);
  EXPECT_NEAR(next.run.initialEnergy.primarySpring / springEnergy(handed.modePosition), 1.0,
              1e-12);
  EXPECT_LT(next.run.balance.relativeError, 1e-3);
  EXPECT_EQ(next.run.particlesOutside, 0);
}

TEST(SteadyStateRun, PrescribedCavityContinuesToo) {
  // The cavity's motion is given: a continued point starts it at X = 0 again, where the
  // chain's previous point ended (whole periods), with the particles as they were.
  Scene scene = testing::table1Scene(40);
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.time.step = 5.0e-6;
  scene.time.settle = 0.2;
  SteadyStateSettings settings;
  settings.blocks = 10;
  settings.maxTime = 2.0;
  const SteadyRun first = runSteadyState(scene, settings);
  scene.excitation.frequency = 11.5;
  const SteadyRun next = runSteadyState(scene, settings, &first.end);
  EXPECT_EQ(next.run.settleSteps, 0);
  // The prescribed cavity's r.m.s. is a / sqrt(2), whatever the particles do.
  EXPECT_NEAR(next.run.rmsDisplacement / (scene.excitation.amplitude / std::sqrt(2.0)), 1.0, 1e-3);
  EXPECT_EQ(next.run.particlesOutside, 0);
  EXPECT_LT(next.run.balance.relativeError, 1e-3);
}

}  // namespace
}  // namespace granudamp

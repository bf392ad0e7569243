// Checkpoints: a run resumed from any of its checkpoints ends with the bits of the run that
// wrote it (settling, the transient, mid-block, a renumbered bed on two threads, a
// steady-state run), a stop writes one and says so, and a foreign state is refused.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <vector>

#include "run_driver.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"
#include "steady_state.hpp"

namespace granudamp {
namespace {

using State = std::vector<unsigned char>;

// Small and short, so that the sanitizer pass can afford it: 60 spheres, 10,000 settling
// and 50,000 excited steps, the last period (44,643 steps) measured.
Scene shortTable1() {
  Scene s = testing::table1Scene(60);
  s.time.settle = 0.02;
  s.time.duration = 0.1;
  s.time.window = 0.09;
  return s;
}

// Every checkpoint a run writes, and its result.
struct Recorded {
  RunResult result;
  std::vector<State> states;
};

Recorded runRecording(const Scene& scene, long interval) {
  Recorded out;
  RunCheckpoints checkpoints;
  checkpoints.intervalSteps = interval;
  checkpoints.write = [&out](const State& s) { out.states.push_back(s); };
  out.result = runSimulation(scene, nullptr, nullptr, &checkpoints);
  return out;
}

RunResult resumeFrom(const Scene& scene, const State& state) {
  RunCheckpoints checkpoints;
  checkpoints.resume = state;
  return runSimulation(scene, nullptr, nullptr, &checkpoints);
}

void expectSameBits(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.stateHash, b.stateHash);
  EXPECT_EQ(a.rmsDisplacement, b.rmsDisplacement);
  EXPECT_EQ(a.rmsInterval.rms.low, b.rmsInterval.rms.low);
  EXPECT_EQ(a.rmsInterval.rms.high, b.rmsInterval.rms.high);
  EXPECT_EQ(a.maxDisplacement, b.maxDisplacement);
  EXPECT_EQ(a.powerInput, b.powerInput);
  EXPECT_EQ(a.balance.residual, b.balance.residual);
  EXPECT_EQ(a.ledger.normalDamping, b.ledger.normalDamping);
  EXPECT_EQ(a.ledger.friction, b.ledger.friction);
  EXPECT_EQ(a.maxOverlapRatio, b.maxOverlapRatio);
  EXPECT_EQ(a.neighborRebuilds, b.neighborRebuilds);
  EXPECT_EQ(a.excitedSteps, b.excitedSteps);
}

TEST(Checkpoint, ResumedFixedRunEndsWithTheSameBits) {
  const Scene scene = shortTable1();
  // Every 7,001 steps: in settling (7,001), in the transient before the window (14,002)
  // and inside the window's one block (28,004 and 56,008).
  const Recorded whole = runRecording(scene, 7001);
  ASSERT_EQ(whole.states.size(), 60000u / 7001u);
  const RunResult uninterrupted = runSimulation(scene);
  expectSameBits(whole.result, uninterrupted);  // writing checkpoints changes nothing
  for (const std::size_t k : {0u, 1u, 3u, 7u}) {
    SCOPED_TRACE("checkpoint " + std::to_string(k));
    expectSameBits(resumeFrom(scene, whole.states[k]), uninterrupted);
  }
}

// A free decay's peaks and a random drive's spectra are in the checkpoint too.
TEST(Checkpoint, ResumedFreeDecayAndRandomDriveEndWithTheSameBits) {
  Scene decay = shortTable1();
  decay.species.front().count = 20;  // the sanitizer pass runs it: a small bed, a long decay
  decay.excitation.mode = ExcitationMode::Free;
  decay.primary.initialDisplacement = 0.005;
  decay.time.duration = 0.3;  // three peaks
  Scene random = shortTable1();
  random.excitation.signal = SignalKind::Random;
  // 20-60 Hz: the window holds a period of the band's bottom, in 20-sample segments.
  random.excitation.random = RandomDrive{2.0, 20.0, 60.0, 3, 1.0, 0.02, 1e-3};
  for (const Scene& scene : {decay, random}) {
    const Recorded whole = runRecording(scene, 15001);
    const RunResult uninterrupted = runSimulation(scene);
    ASSERT_GE(whole.states.size(), 3u);
    for (const State& state : {whole.states[1], whole.states.back()}) {
      const RunResult resumed = resumeFrom(scene, state);
      expectSameBits(resumed, uninterrupted);
      ASSERT_EQ(resumed.decay.has_value(), scene.excitation.mode == ExcitationMode::Free);
      if (resumed.decay) {
        EXPECT_EQ(resumed.decay->peakTime.size(), 3u);
        EXPECT_EQ(resumed.decay->peakTime, uninterrupted.decay->peakTime);
        EXPECT_EQ(resumed.decay->peakAmplitude, uninterrupted.decay->peakAmplitude);
      }
      ASSERT_EQ(resumed.spectra.has_value(), scene.excitation.signal == SignalKind::Random);
      if (resumed.spectra) {
        EXPECT_EQ(resumed.spectra->outputPsd, uninterrupted.spectra->outputPsd);
        EXPECT_EQ(resumed.inputRms, uninterrupted.inputRms);
      }
    }
  }
}

TEST(Checkpoint, ResumedRenumberedBedOnTwoThreadsEndsWithTheSameBits) {
  // Above kSortMinimum particles the bed is renumbered in cell order (here at every rebuild):
  // the state holds the current order, the ids and the histories that follow them.
  Scene scene = testing::table1Scene(600);
  scene.sortInterval = 1;
  scene.cavity.length = 0.12;
  scene.cavity.width = 0.06;
  scene.time.settle = 0.01;
  scene.time.duration = 0.01;
  scene.time.window = 0.0;
  const Recorded whole = runRecording(scene, 3000);  // of 10,000 steps
  ASSERT_EQ(whole.states.size(), 3u);
  ASSERT_GE(whole.result.neighborRebuilds, 4);
  Scene twoThreads = scene;
  twoThreads.threads = 2;
  for (const State& state : {whole.states[0], whole.states[2]}) {
    expectSameBits(resumeFrom(twoThreads, state), whole.result);
  }
}

TEST(Checkpoint, ResumedSteadyStateRunEndsWithTheSameBits) {
  const Scene scene = shortTable1();
  SteadyStateSettings settings;
  settings.blocks = 4;
  settings.precision = 1e-6;  // never reached: the run goes to maxTime, looking on the way
  settings.maxTime = 0.45;
  std::vector<State> states;
  RunCheckpoints writing;
  writing.intervalSteps = 30011;
  writing.write = [&states](const State& s) { states.push_back(s); };
  const SteadyRun whole = runSteadyState(scene, settings, nullptr, &writing);
  ASSERT_GE(states.size(), 7u);
  RunCheckpoints resuming;
  resuming.resume = states[5];
  const SteadyRun resumed = runSteadyState(scene, settings, nullptr, &resuming);
  expectSameBits(resumed.run, whole.run);
  EXPECT_EQ(resumed.blockRms, whole.blockRms);
  EXPECT_EQ(resumed.warmupTime, whole.warmupTime);
  EXPECT_EQ(resumed.end.position, whole.end.position);
}

TEST(Checkpoint, AStopWritesOneAndThrows) {
  const Scene scene = shortTable1();
  std::atomic<bool> stop{false};
  std::vector<State> states;
  RunCheckpoints checkpoints;
  checkpoints.stop = &stop;
  checkpoints.write = [&](const State& s) {
    states.push_back(s);
  };
  // No interval: nothing is written until the stop, which a second thread would set.
  stop = true;
  EXPECT_THROW(runSimulation(scene, nullptr, nullptr, &checkpoints), RunStopped);
  ASSERT_EQ(states.size(), 1u);
  expectSameBits(resumeFrom(scene, states[0]), runSimulation(scene));
}

TEST(Checkpoint, AStateOfAnotherSceneOrATruncatedOneIsRefused) {
  const Recorded small = runRecording(shortTable1(), 20000);
  ASSERT_FALSE(small.states.empty());
  Scene other = shortTable1();
  other.species[0].count = 150;
  EXPECT_THROW(resumeFrom(other, small.states[0]), std::invalid_argument);
  State truncated = small.states[0];
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW(resumeFrom(shortTable1(), truncated), std::invalid_argument);
  State foreign = small.states[0];
  foreign[0] ^= 1;
  EXPECT_THROW(resumeFrom(shortTable1(), foreign), std::invalid_argument);
}

}  // namespace
}  // namespace granudamp

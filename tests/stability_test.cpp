// Hard cases that try to break the engine: stiff contacts, violent shaking, a bed at rest for
// a long time, the conservative limit, extreme particle counts, mixed sizes, the bare
// resonance, 1e8 steps, NaN and infinity, extreme but legal parameters. Each case either stays
// within a stated accuracy or stops with a diagnosis (where, which stage, when, what value,
// and the setting that would work); never silent nonsense.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "scene_builders.hpp"
#include "simulation.hpp"
#include "simulation_error.hpp"

namespace granudamp {
namespace {

using nlohmann::json;
using testing::FloatingPointTraps;

json table1() { return readJsonFile(GRANUDAMP_CASES "/table1.json"); }

json with(json document, const json& settings) {
  for (const auto& [path, value] : settings.items()) setCaseValue(document, path, value, "test");
  return document;
}

// The loader's refusal, all problems in one string ("" when the case is accepted).
std::string refusal(const json& document) {
  try {
    resolveCase(document, "hard.json");
  } catch (const CaseError& e) {
    std::string text;
    for (const std::string& line : e.problems()) text += line + "\n";
    return text;
  }
  return "";
}

// A measured value in the test report (--gtest_output=json:FILE), for the record.
void record(const std::string& name, double value) {
  ::testing::Test::RecordProperty(name, formatValue(value, 4));
}

struct Drift {
  double firstHalf = 0.0, secondHalf = 0.0;  // largest |E - E0| / kinetic energy put in
  double whole() const { return std::max(firstHalf, secondHalf); }
};

// A closed elastic, frictionless box (no excitation, no primary damper): its particles stirred
// at 0.3 m/s; |E - E0| sampled every 100 steps.
Drift conservativeDrift(Scene scene, long steps) {
  scene.contact.alpha = 0.0;
  scene.contact.friction = 0.0;
  scene.contact.tangential = TangentialModel::None;
  scene.primary.damping = 0.0;
  scene.excitation.amplitude = 0.0;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  testing::stir(world, 0.3);
  const EnergyState initial = world.energyState();
  Drift drift;
  for (long s = 1; s <= steps; ++s) {
    world.step();
    if (s % 100 == 0) {
      double& worst = 2 * s <= steps ? drift.firstHalf : drift.secondHalf;
      worst = std::max(worst, std::abs(world.energyState().total() - initial.total()) /
                                  initial.translational);
    }
  }
  return drift;
}

// 1. Contacts 100 times stiffer at the Table-1 step: refused before running, naming the step
// that would work; at that step an elastic, frictionless box keeps its energy over 1e6 steps.
// (Measured: 0.31% / 0.40% of the kinetic energy in the two halves at 10 steps a contact,
// 4.7e-5 / 5.1e-5 at 50.)
TEST(StiffContacts, AreRefusedAtTheDefaultStepAndStableAtTheStepNamed) {
  const json stiff = with(table1(), {{"contact.stiffness_particle", 1.0e9},
                                     {"contact.stiffness_wall", 1.3e9},
                                     {"particles.count", 30}});
  const std::string why = refusal(stiff);
  const std::string lead = "/time/step: must be at most ";
  ASSERT_NE(why.find(lead), std::string::npos) << why;
  // The step named, less the rounding of its 6 printed digits.
  const double largest = (1.0 - 1e-5) * std::stod(why.substr(why.find(lead) + lead.size()));
  EXPECT_LT(largest, 2.0e-6);  // the Table-1 step
  EXPECT_NE(why.find("or use \"auto\""), std::string::npos) << why;

  // At the largest step named (10 steps a contact) and at the accurate one (50 steps), an
  // elastic, frictionless box keeps its energy: within 1% and 1e-4 of the kinetic energy put
  // in, with no runaway (the second half's worst no more than 1.5 times the first half's).
  FloatingPointTraps traps;
  for (const auto& [step, bound] : {std::pair{largest, 1e-2}, std::pair{largest / 5.0, 1e-4}}) {
    SCOPED_TRACE(step);
    const Drift drift = conservativeDrift(
        resolveCase(with(stiff, {{"time.step", step}}), "hard.json").scene, 1'000'000);
    EXPECT_LT(drift.whole(), bound);
    EXPECT_LT(drift.secondHalf, 1.5 * drift.firstHalf);
    record("drift_first_half_at_" + formatValue(step, 4), drift.firstHalf);
    record("drift_second_half_at_" + formatValue(step, 4), drift.secondHalf);
  }
}

// 2. a = 10 mm at 20 Hz (the box at 16 g) with the Table-1 bed: nothing tunnels through a
// moving wall, overlaps stay below 5% of the radius; with a tighter overlap limit the run
// stops and says where.
TEST(ViolentShaking, KeepsEveryParticleInsideAndOverlapsSmall) {
  FloatingPointTraps traps;
  const json violent = with(table1(), {{"excitation.mode", "prescribed"},
                                       {"excitation.amplitude", 0.01},
                                       {"excitation.frequency", 20.0},
                                       {"time.settle", 0.2},
                                       {"time.duration", 0.5},
                                       {"time.window", 0.25}});
  const RunResult r = runSimulation(resolveCase(violent, "hard.json").scene);
  record("max_overlap_ratio", r.maxOverlapRatio);
  record("balance_error", r.balance.relativeError);
  EXPECT_EQ(r.particlesOutside, 0);
  EXPECT_LT(r.maxOverlapRatio, 0.05);
  EXPECT_GT(r.maxOverlapRatio, 0.005);  // the impacts were violent: not a quiet run
  EXPECT_LT(r.balance.relativeError, 1e-3);

  Scene tight = resolveCase(violent, "hard.json").scene;
  tight.limits.maxOverlapRatio = 0.5 * r.maxOverlapRatio;
  try {
    runSimulation(tight);
    FAIL() << "the run crossed the overlap limit without stopping";
  } catch (const SimulationError& e) {
    const Diagnosis& d = e.diagnosis();
    EXPECT_EQ(d.where.rfind("contact ", 0), 0u) << d.where;
    EXPECT_EQ(d.quantity, "overlap / radius");
    EXPECT_GT(d.value, tight.limits.maxOverlapRatio);
    EXPECT_GT(d.step, 0);
    EXPECT_FALSE(d.advice.empty());
    EXPECT_NE(d.stage.find("contact forces"), std::string::npos) << d.stage;
  }
}

// The most particles the placement lattice of a case's cavity holds (from the refusal of more).
int latticeCapacity(const json& document) {
  const std::string full = refusal(with(document, {{"particles.count", 100000}}));
  const std::string lead = "the placement lattice holds ";
  EXPECT_NE(full.find(lead), std::string::npos) << full;
  return std::stoi(full.substr(full.find(lead) + lead.size()));
}

// 2b. An overlap past the limit because the step is far too long for the impact (one sphere at
// 2 m/s into a wall, 1e-4 s steps, about one a contact): the run stops advising a step, and
// at that step the same impact stays under the limit and rebounds elastically.
TEST(OverlapFailure, AdvisesAStepThatWorks) {
  FloatingPointTraps traps;
  Scene scene = testing::isolatedScene(1);
  scene.limits.maxOverlapRatio = 0.05;  // the elastic impact's own peak is 0.026 radii
  const double speed = 2.0, r = 0.003;
  const auto impact = [&](double step) {
    scene.time.step = step;
    World world = testing::worldWith(scene, {Vec3(r + 1e-3, 0.05, 0.05)}, {Vec3(-speed, 0, 0)});
    for (double t = 0.0; t < 2e-3; t += step) world.step();
    return world;
  };
  Remedy advised;
  double named = 0.0;  // the step the advice prints, as a user would type it
  try {
    impact(1e-4);
    FAIL() << "the overlap limit was crossed without stopping";
  } catch (const SimulationError& e) {
    const Diagnosis& d = e.diagnosis();
    EXPECT_EQ(d.quantity, "overlap / radius");
    EXPECT_EQ(d.where, "contact 0-left wall (x = 0)");
    advised = d.remedy;
    ASSERT_EQ(advised.kind, Remedy::Kind::ShortenStep) << d.advice;
    const std::string lead = "the time step 0.0001 s should be at most ";
    ASSERT_NE(d.advice.find(lead), std::string::npos) << d.advice;
    named = std::stod(d.advice.substr(d.advice.find(lead) + lead.size()));
    EXPECT_NEAR(named / advised.maxStep, 1.0, 1e-3) << d.advice;  // printed to 4 digits
    EXPECT_GE(advised.impactSpeed, speed);  // it bounds the speed that caused the overlap
  }
  const World world = impact(named);
  EXPECT_LT(world.maxOverlapRatio(), scene.limits.maxOverlapRatio);
  EXPECT_NEAR(world.particles().velocity(0, 0) / speed, 1.0, 0.01);
}


// 3. A dense bed (a narrow cavity filled to the top of its placement lattice, so that every
// particle is caged by its neighbours) left at rest for 10 s: no jitter grows and, with
// friction, nothing creeps. (In a sparse bed a sphere on the floor rolls on for ever: the
// model, like the paper's, has no rolling resistance.)
TEST(BedAtRest, StaysStillForTenSeconds) {
  FloatingPointTraps traps;
  json narrow = with(table1(), {{"cavity.length", 0.024}, {"cavity.width", 0.024},
                                {"time.step", "auto"}, {"time.steps_per_contact", 12}});
  narrow = with(narrow, {{"particles.count", latticeCapacity(narrow)}});
  Scene scene = resolveCase(narrow, "hard.json").scene;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  const long perSecond = std::lround(1.0 / scene.time.step);
  const double radius = scene.species[0].radius;
  const double scale = 9.81 * world.particles().mass.sum() * radius;  // J: the bed lifted by r
  for (long s = 0; s < 2 * perSecond; ++s) world.step();  // settles
  const Matrix3X settled = world.particles().position;
  double worstKinetic = 0.0, firstSecond = 0.0, lastSecond = 0.0;
  for (long s = 1; s <= 8 * perSecond; ++s) {
    world.step();
    if (s % 1000 == 0) {
      const EnergyState e = world.energyState();
      const double kinetic = e.translational + e.rotational;
      worstKinetic = std::max(worstKinetic, kinetic);
      if (s <= perSecond) firstSecond = std::max(firstSecond, kinetic);
      if (s > 7 * perSecond) lastSecond = std::max(lastSecond, kinetic);
    }
  }
  EXPECT_LT(worstKinetic / scale, 1e-6);
  EXPECT_LT(lastSecond, 1.5 * firstSecond);  // no jitter grows: what motion there is fades
  // Every particle resting on others is caged and carries load: none may creep. The floor
  // layer is exempt: a rattler there may roll (no rolling resistance, as in the paper's model;
  // 3 of its 12 did, by up to 0.8 r).
  const Eigen::VectorXd moved = (world.particles().position - settled).colwise().norm();
  double creep = 0.0;
  int resting = 0;
  for (int i = 0; i < world.particles().size(); ++i) {
    if (settled(1, i) < 1.5 * radius) continue;
    creep = std::max(creep, moved[i]);
    ++resting;
  }
  EXPECT_LT(creep / radius, 1e-5);
  EXPECT_GT(resting, 40);
  record("particles", world.particles().size());
  record("resting_on_others", resting);
  record("worst_kinetic_over_mgr", worstKinetic / scale);
  record("creep_over_radius", creep / radius);
  record("kinetic_first_second_over_last", firstSecond / lastSecond);
  EXPECT_EQ(world.particlesOutside(), 0);
}

// 4. alpha = 0, mu = 0, no primary damper: the energy drift stays bounded over 1e6 steps and
// falls as dt^2 (velocity Verlet), measured over the same simulated time (measured: 2.24e-5
// at 1 us, 5.49e-6 at 0.5 us, order 2.03).
TEST(ConservativeLimit, DriftIsBoundedAndFallsAtSecondOrder) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(30);
  scene.time.step = 1.0e-6;
  const double coarse = conservativeDrift(scene, 1'000'000).whole();
  scene.time.step = 0.5e-6;
  const double fine = conservativeDrift(scene, 2'000'000).whole();
  EXPECT_LT(coarse, 1e-4);
  const double order = std::log2(coarse / fine);
  record("drift_1us", coarse);
  record("drift_0.5us", fine);
  EXPECT_GT(order, 1.7) << coarse << " " << fine;
  EXPECT_LT(order, 2.5) << coarse << " " << fine;
}

// 5. No particles, one, and as many as the placement lattice holds: each runs, none leaves
// the cavity, the energy balance closes; one more than the lattice holds is refused.
TEST(ParticleCounts, NoneOneAndThePackingLimit) {
  FloatingPointTraps traps;
  const int capacity = latticeCapacity(table1());
  EXPECT_NE(refusal(with(table1(), {{"particles.count", capacity + 1}})), "");

  for (const int count : {0, 1, capacity}) {
    SCOPED_TRACE(count);
    const Scene scene = resolveCase(with(table1(), {{"particles.count", count},
                                                    {"time.settle", 0.3},
                                                    {"time.duration", count == capacity ? 0.2 : 1.0},
                                                    {"time.window", 0.1}}),
                                    "hard.json")
                            .scene;
    if (count == capacity) {  // placed without overlap
      const ParticleStore placed = placeParticles(scene);
      double closest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < placed.size(); ++i) {
        for (int j = i + 1; j < placed.size(); ++j) {
          closest = std::min(closest, (placed.position.col(i) - placed.position.col(j)).norm());
        }
      }
      EXPECT_GE(closest, 2.0 * scene.species[0].radius);
    }
    const RunResult r = runSimulation(scene);
    record("max_overlap_ratio_" + std::to_string(count), r.maxOverlapRatio);
    record("balance_error_" + std::to_string(count), r.balance.relativeError);
    EXPECT_EQ(r.particleCount, count);
    EXPECT_EQ(r.particlesOutside, 0);
    EXPECT_TRUE(std::isfinite(r.rmsDisplacement));
    EXPECT_LT(r.balance.relativeError, 1e-3);
    EXPECT_LT(r.maxOverlapRatio, 0.05);
  }
}

// 6. r = 3.0 and 6.5 mm in one shaken bed: every 50 steps the contacts the world computed are
// exactly the overlapping pairs and wall contacts found by brute force.
TEST(MixedSizes, NeighbourSearchMissesNoContactWhileShaken) {
  FloatingPointTraps traps;
  Scene scene = testing::table1Scene(0);
  scene.cavity = CavityGeometry{0.1, 0.06, 0.04, testing::acrylic()};
  scene.species = {Species{0.003, testing::acrylic(), 60}, Species{0.0065, testing::acrylic(), 10}};
  scene.excitation.mode = ExcitationMode::Prescribed;
  scene.excitation.amplitude = 0.001;
  scene.excitation.frequency = 11.0;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  for (int s = 0; s < 250'000; ++s) world.step();  // settles (0.5 s) into a bed
  world.setDrive(CavityDrive::Harmonic);
  const double extent[3] = {scene.cavity.length, scene.cavity.height, scene.cavity.width};
  long checked = 0;
  for (int s = 1; s <= 100'000; ++s) {
    world.step();
    if (s % 50 != 0) continue;
    const ParticleStore& p = world.particles();
    long expected = 0;
    for (int i = 0; i < p.size(); ++i) {
      for (int j = i + 1; j < p.size(); ++j) {
        expected += (p.position.col(i) - p.position.col(j)).norm() < p.radius[i] + p.radius[j];
      }
      Vec3 x = p.position.col(i);
      x.x() -= world.cavityPosition();
      for (int axis = 0; axis < 3; ++axis) {
        expected += x[axis] < p.radius[i];
        expected += x[axis] > extent[axis] - p.radius[i];
      }
    }
    ASSERT_EQ(world.contactCount(), expected) << "step " << s;
    checked += expected;
  }
  record("contacts_checked", static_cast<double>(checked));
  EXPECT_GT(checked, 2000 * 35);  // a bed, not a gas: contacts for half the particles or more
}

// The steady response of the base-excited oscillator to u = a sin(w t), as a phasor.
std::complex<double> steadyPhasor(const PrimarySystem& p, double a, double w) {
  const std::complex<double> i(0.0, 1.0);
  return a * (p.stiffness + i * p.damping * w) /
         (p.stiffness - p.mass * w * w + i * p.damping * w);
}

// m x'' + c x' + k x = k u + c u' from rest: the steady response plus the decaying free
// motion that cancels it at t = 0.
double bareResponse(const PrimarySystem& p, double a, double w, double t) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> gain = steadyPhasor(p, a, w);
  const double wn = std::sqrt(p.stiffness / p.mass);
  const double zeta = p.damping / (2.0 * std::sqrt(p.stiffness * p.mass));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double x0 = std::imag(gain), v0 = std::imag(gain * i * w);  // particular, t = 0
  const double A = -x0, B = (-v0 + zeta * wn * A) / wd;
  return std::imag(gain * std::exp(i * w * t)) +
         std::exp(-zeta * wn * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
}

// 7. No particles, zeta = 0.0027, driven at resonance from rest: the amplitude grows along the
// closed-form envelope for 60 s (12 decay times, to the steady 187 a), no blow-up. The bound
// holds the engine's first-order error: the damper acts on half-step velocities, which shifts
// the resonance by c dt / 4m of itself, 3.7e-4 of the amplitude at resonance (measured 3.8e-4).
TEST(BareResonance, GrowsAlongTheClosedFormFor60Seconds) {
  FloatingPointTraps traps;
  Scene scene;
  scene.species.clear();
  scene.time.step = 1.0e-5;
  const double wn = std::sqrt(scene.primary.stiffness / scene.primary.mass);
  scene.excitation.frequency = wn / (2.0 * M_PI);
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  const double w = wn, a = scene.excitation.amplitude;
  const double steady = std::abs(steadyPhasor(scene.primary, a, w));
  double worst = 0.0, largest = 0.0;
  for (long s = 1; s <= 6'000'000; ++s) {
    world.step();
    const double expected = bareResponse(scene.primary, a, w, world.driveTime());
    worst = std::max(worst, std::abs(world.cavityPosition() - expected));
    largest = std::max(largest, std::abs(world.cavityPosition()));
  }
  record("worst_error_over_steady_amplitude", worst / steady);
  record("largest_over_a", largest / a);
  EXPECT_LT(worst / steady, 1e-3);
  EXPECT_GT(largest / a, 100.0);  // the resonance did build up: Q = 1 / (2 zeta) = 186
}

// 8. 1e8 steps of the driven primary: time is n dt exactly, and the motion is still the
// closed form's steady state (no drift of the cavity position).
TEST(LongRun, HundredMillionStepsKeepTimeAndPosition) {
  Scene scene;
  scene.species.clear();
  scene.time.step = 1.0e-5;
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Coupled);
  const double w = 2.0 * M_PI * scene.excitation.frequency, a = scene.excitation.amplitude;
  constexpr long kSteps = 100'000'000;
  const long period = std::lround(1.0 / (scene.excitation.frequency * scene.time.step));
  double mean = 0.0, worst = 0.0;
  for (long s = 1; s <= kSteps; ++s) {
    world.step();
    if (s > kSteps - period) {
      mean += world.cavityPosition() / static_cast<double>(period);
      const double expected = bareResponse(scene.primary, a, w, world.driveTime());
      worst = std::max(worst, std::abs(world.cavityPosition() - expected));
    }
  }
  // The drive's time is n dt, not a sum of 1e8 steps (which would be some 2e-6 s off by now
  // and put the support 1e-4 a off its phase): the support is a sin(w n dt), to 1e-9 a.
  const long double exactTime = static_cast<long double>(kSteps) * scene.time.step;
  EXPECT_NEAR(world.primary().support,
              static_cast<double>(a * std::sin(static_cast<long double>(w) * exactTime)), 1e-9 * a);
  const double steady = std::abs(steadyPhasor(scene.primary, a, w));
  record("mean_over_steady_amplitude", std::abs(mean) / steady);
  record("worst_error_over_steady_amplitude", worst / steady);
  EXPECT_LT(std::abs(mean) / steady, 1e-4);
  EXPECT_LT(worst / steady, 1e-4);
}

// 9. A NaN or infinity put into a particle's state stops the next step, naming that particle
// (not a neighbour it poisoned), the stage and the step.
TEST(NonFinite, StopsTheStepItAppearsInNamingTheParticle) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    for (const int field : {0, 1, 2}) {  // position, velocity, angular velocity
      SCOPED_TRACE(std::to_string(bad) + " in field " + std::to_string(field));
      Scene scene = testing::table1Scene(100);
      World world(scene, placeParticles(scene));
      world.setDrive(CavityDrive::Held);
      for (int s = 0; s < 20'000; ++s) world.step();  // a settled bed: every particle touches
      ParticleStore& p = world.mutableParticles();
      const int victim = 37;
      Matrix3X& target = field == 0 ? p.position : field == 1 ? p.velocity : p.angularVelocity;
      target(1, victim) = bad;
      const long step = world.stepIndex();
      try {
        world.step();
        FAIL() << "the step went on";
      } catch (const SimulationError& e) {
        const Diagnosis& d = e.diagnosis();
        EXPECT_EQ(d.where, "particle " + std::to_string(p.id[victim]));
        EXPECT_EQ(d.step, step + 1);
        // The phase and the stage, as docs/physics.md promises them.
        EXPECT_EQ(d.stage, "settling, contact forces");
        EXPECT_FALSE(d.advice.empty());
      }
    }
  }
}

// 10. Extreme but legal parameters: each runs with the energy balance closed and every
// particle inside (the issue allows a refusal with a reason; none of these needs one).
// Two centres at the same point (a hand-built state, or two particles fed the same position):
// the pair has no normal. The step stops at once with a diagnosis naming one of the two, not
// a bed of NaNs later. And a primary mass driven to a non-finite state (an infinite spring)
// is named as the primary, with its quantity.
TEST(NonFinite, CoincidentCentresAndANonFinitePrimaryAreNamed) {
  Scene scene = testing::isolatedScene(3);
  World world = testing::worldWith(
      scene, {Vec3(0.05, 0.05, 0.05), Vec3(0.05, 0.05, 0.05), Vec3(0.02, 0.02, 0.02)},
      {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  try {
    world.step();
    FAIL() << "the step went on with two coincident centres";
  } catch (const SimulationError& e) {
    const Diagnosis& d = e.diagnosis();
    EXPECT_TRUE(d.where == "particle 0" || d.where == "particle 1") << d.where;
    EXPECT_EQ(d.stage, "settling, contact forces");
    EXPECT_EQ(d.step, 1);
    EXPECT_FALSE(d.advice.empty());
  }

  Scene primary = testing::table1Scene(0);
  primary.primary.stiffness = std::numeric_limits<double>::infinity();
  World bare(primary, placeParticles(primary));
  bare.setDrive(CavityDrive::Coupled);
  try {
    for (int k = 0; k < 10; ++k) bare.step();
    FAIL() << "the step went on with a non-finite primary";
  } catch (const SimulationError& e) {
    EXPECT_EQ(e.diagnosis().where, "primary");
    EXPECT_EQ(e.diagnosis().quantity, "primary displacement");
  }
}

TEST(ExtremeParameters, RunWithTheBalanceClosedOrAreRefused) {
  const std::vector<json> cases = {
      {{"contact.friction", 10.0}},
      {{"contact.restitution", 0.1}},
      {{"contact.restitution", 1.0}},
      // Light spheres make short contacts and a short automatic step: 50 of them, not 200.
      {{"particles.material", {{"density", 10.0}, {"youngs_modulus", 3.2e9}, {"poisson_ratio", 0.35}}},
       {"particles.count", 50}},
      {{"particles.material", "lead"}, {"particles.mass_ratio", 0.5}},
  };
  for (const json& settings : cases) {
    SCOPED_TRACE(settings.dump());
    json document = with(table1(), settings);
    document = with(document, {{"time.settle", 0.2}, {"time.duration", 0.5}, {"time.window", 0.2},
                               {"time.step", "auto"}});
    ASSERT_EQ(refusal(document), "");
    std::string name;  // a property name without quotes: "contact.friction=10"
    for (const auto& [path, value] : settings.items()) {
      name += (name.empty() ? "" : " ") + path + "=" +
              (value.is_string() ? value.get<std::string>() : std::string(value.is_object() ? "custom" : value.dump()));
    }
    FloatingPointTraps traps;
    const RunResult r = runSimulation(resolveCase(document, "hard.json").scene);
    ::testing::Test::RecordProperty(
        name, "ran: balance " + formatValue(r.balance.relativeError, 3) + ", overlap " +
                  formatValue(r.maxOverlapRatio, 3) + ", " + std::to_string(r.particleCount) +
                  " particles, step " + formatValue(r.timeStep, 3) + " s, " +
                  formatValue(r.wallSeconds, 3) + " s wall");
    EXPECT_EQ(r.particlesOutside, 0);
    EXPECT_LT(r.maxOverlapRatio, 0.05);
    EXPECT_LT(r.balance.relativeError, 1e-3);
    EXPECT_TRUE(std::isfinite(r.rmsDisplacement));
  }
}

}  // namespace
}  // namespace granudamp

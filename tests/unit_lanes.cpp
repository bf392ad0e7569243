// The contact law on lanes: each instruction set's kernel gives the same bits, a lane's
// result does not depend on its neighbours or the batch's length, and no lane (an ended
// contact, a spring of zero length, a padded tail) raises a floating-point exception.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "contact_kernel.hpp"
#include "contact_law.hpp"
#include "contact_stage.hpp"
#include "neighbor_list.hpp"
#include "scene_builders.hpp"

namespace granudamp {
namespace {

// Contacts of every kind the law meets in a shaken bed: live and just ended, sticking and
// slipping, springs of zero length and springs along the normal, fast and slow slip.
ContactLanes randomLanes(unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ContactSettings settings;
  settings.friction = 0.52;
  const PairCoefficients c = makePairCoefficients(0.003, 1e-3, Material{1200.0, 4e9, 0.35}, 0.003,
                                                  1e-3, Material{1200.0, 4e9, 0.35}, settings, 1e7);
  ContactLanes lanes;
  for (int l = 0; l < ContactLanes::kWidth; ++l) {
    const Vec3 n = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
    const double overlap = l % 5 == 0 ? -1e-6 * unit(random) : 6e-5 * unit(random);
    const Vec3 v = (l % 3 == 0 ? 1e-4 : 0.3) * Vec3(gauss(random), gauss(random), gauss(random));
    ContactHistory h;
    if (l % 4 == 1) h.spring = Vec3(gauss(random), gauss(random), gauss(random)) * 1e-5;
    if (l % 7 == 2) h.spring = 1e-5 * n;  // no part in the tangent plane
    h.tangentialForce = Vec3(gauss(random), gauss(random), gauss(random)) * 0.1;
    h.springEnergy = 1e-8 * unit(random);
    h.dampingForce = 0.05 * gauss(random);
    loadLane(lanes, l, n, overlap, v, c, h);
  }
  return lanes;
}

template <class Model>
void expectAvx512MatchesPortable(std::size_t index) {
  for (const ForcePrecision precision : {ForcePrecision::Double, ForcePrecision::Single}) {
    for (const int count : {1, 7, 63, ContactLanes::kWidth}) {
      ContactLanes portable = randomLanes(static_cast<unsigned>(index * 100 + count));
      ContactLanes avx512 = portable;
      testing::FloatingPointTraps traps;
      const auto table = static_cast<std::size_t>(precision);
      lane_isa::portable()[table][index](portable, count, 2e-6, 1e-3);
      lane_isa::avx512()[table][index](avx512, count, 2e-6, 1e-3);
      EXPECT_EQ(std::memcmp(&portable, &avx512, sizeof(ContactLanes)), 0)
          << "model " << index << ", precision " << table << ", " << count << " lanes";
    }
  }
}

#if defined(GRANUDAMP_HAVE_AVX512)
TEST(ContactLanes, Avx512KernelGivesThePortableKernelsBits) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512dq") ||
      !__builtin_cpu_supports("avx512vl") || !__builtin_cpu_supports("avx512bw")) {
    GTEST_SKIP() << "this processor has no AVX-512";
  }
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (expectAvx512MatchesPortable<std::variant_alternative_t<I, AnyContactModel>>(I), ...);
  }(std::make_index_sequence<std::variant_size_v<AnyContactModel>>{});
}
#endif

// A batch gives each lane what that contact alone gives: nothing leaks across lanes, and the
// vector loop's tail (63 lanes) is handled like its body.
TEST(ContactLanes, ABatchGivesEachContactWhatItGivesAlone) {
  using Model = ContactModel<true, TangentialModel::Mindlin>;
  const LaneKernel kernel = laneKernel(AnyContactModel{Model{}});
  const ContactLanes loaded = randomLanes(3);
  ContactLanes batch = loaded;
  testing::FloatingPointTraps traps;
  kernel(batch, 63, 2e-6, 1e-3);
  for (int l = 0; l < 63; ++l) {
    ContactLanes single;
    loadLane(single, 0, laneNormal(loaded, l), loaded.delta[l],
             Vec3(loaded.vx[l], loaded.vy[l], loaded.vz[l]),
             PairCoefficients{loaded.kn[l], loaded.dampN[l], loaded.kt[l], loaded.dampT[l],
                              loaded.mu[l], loaded.slipDashpot[l]},
             laneHistory(loaded, l));
    kernel(single, 1, 2e-6, 1e-3);
    EXPECT_EQ(laneForce(single, 0), laneForce(batch, l)) << l;
    EXPECT_EQ(laneHistory(single, 0).spring, laneHistory(batch, l).spring) << l;
    EXPECT_EQ(single.frictionWork[0], batch.frictionWork[l]) << l;
    EXPECT_EQ(single.dampingWork[0], batch.dampingWork[l]) << l;
  }
  // The 64th lane was not evaluated: its input is still there.
  EXPECT_EQ(std::memcmp(batch.forceX + 63, loaded.forceX + 63, sizeof(double)), 0);
  EXPECT_EQ(batch.springX[63], loaded.springX[63]);
}

// The single-precision law is the double one rounded: forces, springs and works agree to a
// few float roundings (float's epsilon is 6e-8; a wrong term would be off by far more).
TEST(ContactLanes, SinglePrecisionIsTheDoubleLawRounded) {
  using Model = ContactModel<true, TangentialModel::Mindlin>;
  const ContactLanes loaded = randomLanes(5);
  ContactLanes reference = loaded, single = loaded;
  testing::FloatingPointTraps traps;
  laneKernel(AnyContactModel{Model{}}, ForcePrecision::Double)(reference, 64, 2e-6, 1e-3);
  laneKernel(AnyContactModel{Model{}}, ForcePrecision::Single)(single, 64, 2e-6, 1e-3);
  int live = 0;
  for (int l = 0; l < ContactLanes::kWidth; ++l) {
    // A spring along the normal (randomLanes) keeps only its rounding error in the tangent
    // plane, which the turn stretches to the spring's length: a direction each precision
    // draws from its own rounding.
    if (l % 7 == 2) continue;
    const Vec3 f = laneForce(reference, l);
    EXPECT_LE((laneForce(single, l) - f).norm(), 1e-5 * f.norm()) << l;
    const Vec3 spring = laneHistory(reference, l).spring;
    EXPECT_LE((laneHistory(single, l).spring - spring).norm(), 1e-5 * spring.norm()) << l;
    EXPECT_NEAR(single.springEnergy[l], reference.springEnergy[l],
                1e-5 * reference.springEnergy[l]) << l;
    // A work is a difference of nearly equal energies: compared against what it is made of.
    EXPECT_NEAR(single.frictionWork[l], reference.frictionWork[l],
                1e-5 * (loaded.springEnergy[l] + reference.springEnergy[l])) << l;
    live += reference.delta[l] > 0.0 && f.norm() > 0.0;
  }
  EXPECT_GT(live, 40);
}

// A contact that has ended (overlap <= 0) gives no force, releases its history, and books the
// last half of its trapezoids and its stored spring energy as dissipation.
TEST(ContactLanes, AnEndedContactReleasesItsHistory) {
  using Model = ContactModel<true, TangentialModel::Mindlin>;
  ContactSettings settings;
  const PairCoefficients c = makePairCoefficients(0.003, 1e-3, Material{1200.0, 4e9, 0.35}, 0.003,
                                                  1e-3, Material{1200.0, 4e9, 0.35}, settings, 1e7);
  const ContactHistory before{Vec3(1e-6, 0, 0), Vec3(-0.2, 0, 0), 3e-9, 0.04};
  ContactHistory h = before;
  EnergyLedger ledger;
  const Vec3 n(0, 1, 0), v(0.1, -0.05, 0);
  const double dt = 2e-6;
  testing::FloatingPointTraps traps;
  const ContactForce f = evaluateContact<Model>(c, 1e-3, n, -1e-7, v, dt, h, ledger);
  EXPECT_EQ(f.force, Vec3::Zero());
  EXPECT_EQ(h.spring, Vec3::Zero());
  EXPECT_EQ(h.tangentialForce, Vec3::Zero());
  EXPECT_EQ(h.springEnergy, 0.0);
  EXPECT_EQ(h.dampingForce, 0.0);
  EXPECT_DOUBLE_EQ(ledger.normalDamping, 0.5 * before.dampingForce * v.dot(n) * dt);
  EXPECT_DOUBLE_EQ(ledger.friction,
                   -0.5 * before.tangentialForce.dot(v) * dt + before.springEnergy);
}


// A settled bed's contacts as the stages see them, with histories and flags drawn at random
// (some entries touching, some apart, some walls touching), for the stages of both
// instruction sets to run on copies of.
struct StageInputs {
  ParticleStore particles;
  NeighborList list;
  std::vector<PairCoefficients> pair, wall;
  std::vector<ContactHistory> wallHistory;
  std::vector<double> wallPush;
  std::vector<unsigned char> wallTouching;
  std::vector<char> outside;
  std::vector<DissipationSums> blocks;
};

StageInputs stageInputs(bool twoSpecies) {
  Scene scene = testing::table1Scene(150);
  if (twoSpecies) {
    scene.species = {Species{0.003, testing::acrylic(), 100}, Species{0.002, testing::acrylic(), 50}};
  }
  World world(scene, placeParticles(scene));
  world.setDrive(CavityDrive::Held);
  for (int s = 0; s < 60'000; ++s) world.step();  // landed: overlaps with each other and the floor
  StageInputs in;
  in.particles = world.particles();
  std::mt19937_64 random(11);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < in.particles.size(); ++i) {
    in.particles.velocity.col(i) = 0.05 * Vec3(gauss(random), gauss(random), gauss(random));
    in.particles.angularVelocity.col(i) = 20.0 * Vec3(gauss(random), gauss(random), gauss(random));
  }
  in.list.configure(scene.cavity, 0.003, 0.2 * 0.003);
  in.list.rebuild(in.particles, 0.0);
  const auto randomHistory = [&] {
    return ContactHistory{1e-6 * Vec3(gauss(random), gauss(random), gauss(random)),
                          0.01 * Vec3(gauss(random), gauss(random), gauss(random)),
                          1e-9 * std::abs(gauss(random)), 0.01 * gauss(random)};
  };
  for (std::size_t k = 0; k < in.list.history.size(); ++k) {
    in.list.touching[k] = random() % 3 == 0;
    if (in.list.touching[k]) in.list.history[k] = randomHistory();
  }
  const int n = in.particles.size();
  in.wallHistory.assign(6 * static_cast<std::size_t>(n), ContactHistory{});
  in.wallPush.assign(6 * kPushDoubles * static_cast<std::size_t>(n), 0.0);
  in.wallTouching.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; i += 5) {  // some touch walls they have already left
    in.wallTouching[i] = static_cast<unsigned char>(1u << (random() % 6));
    for (int w = 0; w < 6; ++w) {
      if (in.wallTouching[i] & (1u << w)) in.wallHistory[6 * i + w] = randomHistory();
    }
  }
  in.outside.assign(static_cast<std::size_t>(n), 0);
  in.blocks.assign(static_cast<std::size_t>(n / kLedgerBlock + 1), DissipationSums{});
  for (std::size_t si = 0; si < scene.species.size(); ++si) {
    for (std::size_t sj = 0; sj < scene.species.size(); ++sj) {
      const Species& a = scene.species[si];
      const Species& b = scene.species[sj];
      in.pair.push_back(makePairCoefficients(a.radius, sphereMass(a), a.material, b.radius,
                                             sphereMass(b), b.material, scene.contact,
                                             scene.contact.stiffnessParticle));
    }
    const Species& a = scene.species[si];
    in.wall.push_back(makePairCoefficients(a.radius, sphereMass(a), a.material, kInfinite,
                                           kInfinite, scene.cavity.material, scene.contact,
                                           scene.contact.stiffnessWall));
  }
  return in;
}

// Everything a stage writes, as bytes.
std::string stageOutputs(const StageInputs& s, const StageTally& pairs, const StageTally& walls,
                         const std::vector<double>& wallForceX) {
  std::string out;
  const auto add = [&out](const auto& v) {
    out.append(reinterpret_cast<const char*>(v.data()), sizeof(v[0]) * v.size());
  };
  add(s.list.history);
  add(s.list.push);
  add(s.list.pushIncoming);
  add(s.list.touching);
  add(s.wallHistory);
  add(s.wallPush);
  add(s.wallTouching);
  add(s.outside);
  add(s.blocks);
  add(wallForceX);
  for (const StageTally* t : {&pairs, &walls}) {
    const double numbers[] = {t->worstRatio, t->worstDelta};
    const int ints[] = {t->worstI, t->worstJ, t->wallForces, static_cast<int>(t->wallsTouched)};
    out.append(reinterpret_cast<const char*>(numbers), sizeof numbers);
    out.append(reinterpret_cast<const char*>(ints), sizeof ints);
  }
  return out;
}

// Runs one instruction set's stages over particles [begin, end) of `s`.
std::string runStagesOn(const lane_isa::StageTables& isa, std::size_t model,
                        ForcePrecision precision, StageInputs& s, int begin, int end) {
  const ParticleStore& p = s.particles;
  const ParticleColumns particles{p.position.data(), p.velocity.data(),
                                  p.angularVelocity.data(), p.radius.data(), p.species.data()};
  const int species = static_cast<int>(s.wall.size());
  const PairColumns pairs{s.list.first.data(),   s.list.neighbors.data(),
                          s.list.touching.data(), reinterpret_cast<double*>(s.list.history.data()),
                          s.list.push.data(),    s.list.incomingSlot.data(),
                          s.list.pushIncoming.data()};
  const WallColumns walls{s.wallTouching.data(),
                          reinterpret_cast<double*>(s.wallHistory.data()),
                          s.wallPush.data(),
                          {0.058, 0.038, 0.038},
                          {1e-4, 0.0, 0.0},
                          {0.02, 0.0, 0.0}};
  std::vector<int> active(s.list.neighbors.size() + 6 * static_cast<std::size_t>(p.size()));
  std::vector<double> wallForceX(static_cast<std::size_t>(p.size()));
  const auto table = static_cast<std::size_t>(precision);
  ContactLanes lanes;
  StageTally pairTally{s.blocks.data()};
  isa.pairs[table][model](particles,
                          CoefficientTable{reinterpret_cast<const double*>(s.pair.data()), species},
                          pairs, s.list.offsets[begin], s.list.offsets[end], active.data(), lanes,
                          2e-6, 1e-3, pairTally);
  StageTally wallTally{s.blocks.data()};
  wallTally.wallForceX = wallForceX.data();
  isa.walls[table][model](particles,
                          CoefficientTable{reinterpret_cast<const double*>(s.wall.data()), species},
                          walls, begin, end, active.data(), s.outside.data(), lanes, 2e-6, 1e-3,
                          wallTally);
  return stageOutputs(s, pairTally, wallTally, wallForceX);
}

std::string runStages(const lane_isa::StageTables& isa, std::size_t model,
                      ForcePrecision precision, const StageInputs& in, int begin, int end) {
  StageInputs s = in;
  return runStagesOn(isa, model, precision, s, begin, end);
}

// The same particles' passes of one instruction set on a copy: the state they write.
std::string runPasses(const lane_isa::StageTables& isa, bool rotation, const StageInputs& in,
                      int begin, int end) {
  StageInputs s = in;
  ParticleStore& p = s.particles;
  const ParticleFinish finish{p.mass.data(),       p.invMass.data(),
                              p.invInertia.data(), p.radius.data(),
                              p.position.data(),   p.velocity.data(),
                              p.angularVelocity.data(), p.force.data(),
                              p.torque.data(),     s.list.offsets.data(),
                              s.list.incomingOffsets.data(), s.list.pushIncoming.data(),
                              s.list.push.data(),  s.wallTouching.data(),
                              s.wallPush.data(),   {0.0, -9.81, 0.0},
                              1e-6};
  const bool finite = isa.finish[rotation](finish, begin, end);
  Matrix3X atBuild = p.position;
  atBuild.row(0).array() += 1e-4;  // the cavity's shift below, so a few move past the limit
  const ParticleAdvance advance{p.force.data(),    p.torque.data(),
                                p.invMass.data(),  p.invInertia.data(),
                                p.velocity.data(), p.angularVelocity.data(),
                                p.position.data(), atBuild.data(),
                                -1e-4,             1e-16,
                                1e-6,              2e-6};
  const bool moved = isa.advance[rotation](advance, begin, end);
  std::string out;
  for (const Matrix3X* m : {&p.position, &p.velocity, &p.angularVelocity, &p.force, &p.torque}) {
    out.append(reinterpret_cast<const char*>(m->data()), sizeof(double) * m->size());
  }
  out += finite ? 'f' : '-';
  out += moved ? 'm' : '-';
  return out;
}

#if defined(GRANUDAMP_HAVE_AVX512)
// Each instruction set's contact stages and particle passes give the same bits, for every
// model, both precisions, one species and two, over the whole bed and over ranges that
// start and end inside a vector (the vector code's tails).
TEST(ContactStages, Avx512StagesGiveThePortableStagesBits) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512dq") ||
      !__builtin_cpu_supports("avx512vl") || !__builtin_cpu_supports("avx512bw")) {
    GTEST_SKIP() << "this processor has no AVX-512";
  }
  for (const bool twoSpecies : {false, true}) {
    const StageInputs in = stageInputs(twoSpecies);
    const int n = in.particles.size();
    // Pushes for the passes to sum: the portable stages' of the paper's model.
    StageInputs pushed = in;
    runStagesOn(lane_isa::portableStages(), 3, ForcePrecision::Double, pushed, 0, n);
    ASSERT_GT(std::count_if(pushed.list.push.begin(), pushed.list.push.end(),
                            [](double f) { return f != 0.0; }), 600);
    for (const auto& [begin, end] : {std::pair{0, n}, std::pair{3, n - 5}, std::pair{9, 10}}) {
      testing::FloatingPointTraps traps;
      for (std::size_t model = 0; model < std::variant_size_v<AnyContactModel>; ++model) {
        for (const ForcePrecision precision : {ForcePrecision::Double, ForcePrecision::Single}) {
          EXPECT_EQ(runStages(lane_isa::portableStages(), model, precision, in, begin, end),
                    runStages(lane_isa::avx512Stages(), model, precision, in, begin, end))
              << "model " << model << ", particles " << begin << "-" << end;
        }
      }
      for (const bool rotation : {false, true}) {
        EXPECT_EQ(runPasses(lane_isa::portableStages(), rotation, pushed, begin, end),
                  runPasses(lane_isa::avx512Stages(), rotation, pushed, begin, end))
            << "rotation " << rotation << ", particles " << begin << "-" << end;
      }
    }
  }
}
#endif

}  // namespace
}  // namespace granudamp

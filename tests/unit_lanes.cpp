// The contact law on lanes: each instruction set's kernel gives the same bits, a lane's
// result does not depend on its neighbours or the batch's length, and no lane (an ended
// contact, a spring of zero length, a padded tail) raises a floating-point exception.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "contact_kernel.hpp"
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

}  // namespace
}  // namespace granudamp

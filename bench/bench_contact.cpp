// The contact kernel alone: the lanes' kernel for each compiled model on a stream of
// contacts (overlaps, normals and relative velocities as in a shaken Table-1 bed), in
// contacts per second (items_per_second), on this machine's kernel (GRANUDAMP_ISA=portable:
// the portable one). The histories are loaded once; the kernel carries them from pass to pass.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "contact_kernel.hpp"
#include "scene_builders.hpp"

namespace {

using namespace granudamp;

struct ContactSample {
  Vec3 normal, relativeVelocity;
  double overlap;
};

std::vector<ContactSample> samples(std::size_t count) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> overlap(1e-7, 6e-5);  // up to 2% of r = 3 mm
  std::vector<ContactSample> out(count);
  for (ContactSample& c : out) {
    c.normal = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
    c.relativeVelocity = 0.1 * Vec3(gauss(random), gauss(random), gauss(random));
    c.overlap = overlap(random);
  }
  return out;
}

// Argument: the ForcePrecision (0 double, 1 single).
template <class Model>
void BM_Contact(benchmark::State& state) {
  const auto precision = static_cast<ForcePrecision>(state.range(0));
  const Scene scene = granudamp::testing::table1Scene(2);
  const Species& s = scene.species[0];
  const double mass = sphereMass(s);
  const PairCoefficients c = makePairCoefficients(s.radius, mass, s.material, s.radius, mass,
                                                  s.material, scene.contact,
                                                  scene.contact.stiffnessParticle);
  // 4096 contacts in 64 batches: 900 KiB, in L2 like a bed's contacts.
  const std::vector<ContactSample> contacts = samples(4096);
  std::vector<ContactLanes> batches(contacts.size() / ContactLanes::kWidth);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const ContactSample& x = contacts[k];
    loadLane(batches[k / ContactLanes::kWidth], static_cast<int>(k % ContactLanes::kWidth),
             x.normal, x.overlap, x.relativeVelocity, c, ContactHistory{});
  }
  const LaneKernel kernel = laneKernel(AnyContactModel{Model{}}, precision);
  for (auto _ : state) {
    for (ContactLanes& batch : batches) {
      kernel(batch, ContactLanes::kWidth, scene.time.step, scene.contact.slipVelocity);
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(contacts.size()));
  state.SetLabel(std::string(laneIsa()) +
                 (precision == ForcePrecision::Single ? ", single" : ", double"));
}

}  // namespace

BENCHMARK(BM_Contact<ContactModel<false, TangentialModel::None>>)
    ->Name("BM_Contact/elastic")->ArgName("single")->Arg(0)->Arg(1);
BENCHMARK(BM_Contact<ContactModel<true, TangentialModel::None>>)
    ->Name("BM_Contact/damped")->ArgName("single")->Arg(0)->Arg(1);
BENCHMARK(BM_Contact<ContactModel<true, TangentialModel::Mindlin>>)
    ->Name("BM_Contact/damped_mindlin")->ArgName("single")->Arg(0)->Arg(1);
BENCHMARK(BM_Contact<ContactModel<true, TangentialModel::Sliding>>)
    ->Name("BM_Contact/damped_sliding")->ArgName("single")->Arg(0)->Arg(1);
BENCHMARK_MAIN();

// The contact kernel alone: evaluateContact for each compiled model on a stream of
// contacts (overlaps, normals and relative velocities as in a shaken Table-1 bed), in
// contacts per second (items_per_second).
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

template <class Model>
void BM_Contact(benchmark::State& state) {
  const Scene scene = granudamp::testing::table1Scene(2);
  const Species& s = scene.species[0];
  const double mass = sphereMass(s);
  const PairCoefficients c = makePairCoefficients(s.radius, mass, s.material, s.radius, mass,
                                                  s.material, scene.contact,
                                                  scene.contact.stiffnessParticle);
  const std::vector<ContactSample> contacts = samples(4096);  // 4096 histories: in L2
  std::vector<ContactHistory> history(contacts.size());
  EnergyLedger ledger;
  Vec3 total = Vec3::Zero();
  for (auto _ : state) {
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const ContactSample& x = contacts[k];
      total += evaluateContact<Model>(c, scene.contact.slipVelocity, x.normal, x.overlap,
                                      x.relativeVelocity, scene.time.step, history[k], ledger)
                   .force;
    }
  }
  benchmark::DoNotOptimize(total);
  benchmark::DoNotOptimize(ledger);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(contacts.size()));
}

}  // namespace

BENCHMARK(BM_Contact<ContactModel<false, TangentialModel::None>>)->Name("BM_Contact/elastic");
BENCHMARK(BM_Contact<ContactModel<true, TangentialModel::None>>)->Name("BM_Contact/damped");
BENCHMARK(BM_Contact<ContactModel<true, TangentialModel::Mindlin>>)
    ->Name("BM_Contact/damped_mindlin");
BENCHMARK(BM_Contact<ContactModel<true, TangentialModel::Sliding>>)
    ->Name("BM_Contact/damped_sliding");
BENCHMARK_MAIN();

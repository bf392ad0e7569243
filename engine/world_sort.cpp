// World's renumbering: the particles put in the neighbour list's cell order, every column
// and contact following them.
#include <utility>
#include <vector>

#include "world.hpp"

namespace granudamp {

namespace {

// a = a[order], column by column (Eigen) or in runs of `stride` elements (std::vector),
// through a scratch of the same shape that keeps a's old buffer: after the first sort,
// sorting allocates nothing.
template <class Columns>
void permuteColumns(Columns& a, const std::vector<int>& order, Columns& scratch) {
  scratch.resize(a.rows(), a.cols());
  for (std::size_t k = 0; k < order.size(); ++k) scratch.col(k) = a.col(order[k]);
  a.swap(scratch);
}
template <class Elements>
void permuteElements(Elements& a, const std::vector<int>& order, Elements& scratch,
                     int stride = 1) {
  scratch.resize(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int s = 0; s < stride; ++s) scratch[stride * k + s] = a[stride * order[k] + s];
  }
  std::swap(a, scratch);
}

}  // namespace

void World::sortByCell() {
  const std::vector<int>& order = neighbors_.cellOrder(particles_, primary_.position);
  const int n = particles_.size();
  SortScratch& t = sortScratch_;
  t.newIndexOf.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) t.newIndexOf[order[k]] = k;
  ParticleStore& p = particles_;
  for (Matrix3X* m : {&p.position, &p.velocity, &p.angularVelocity, &p.force, &p.torque}) {
    permuteColumns(*m, order, t.columns3);
  }
  permuteColumns(p.orientation, order, t.columns4);
  for (Eigen::VectorXd* v : {&p.radius, &p.mass, &p.invMass, &p.invInertia}) {
    permuteElements(*v, order, t.numbers);
  }
  permuteElements(p.species, order, t.integers);
  permuteElements(p.id, order, t.integers);
  permuteElements(walls_.history, order, t.wallHistory, 6);
  permuteElements(walls_.push, order, t.wallPush, 6 * kPushDoubles);
  permuteElements(walls_.touching, order, t.wallTouching);
  permuteElements(walls_.outside, order, t.outside);
  neighbors_.renumber(t.newIndexOf);
}

}  // namespace granudamp

// World's checkpoint: everything the next steps depend on, written and read back.
#include "world.hpp"

namespace granudamp {

void World::saveState(ByteWriter& out) const {
  const ParticleStore& p = particles_;
  out.value(p.size());
  for (const Matrix3X* m : {&p.position, &p.velocity, &p.angularVelocity, &p.force, &p.torque}) {
    out.matrix(*m);
  }
  out.matrix(p.orientation);
  for (const Eigen::VectorXd* v : {&p.radius, &p.mass, &p.invMass, &p.invInertia}) {
    out.matrix(*v);
  }
  out.values(p.species);
  out.values(p.id);
  neighbors_.save(out);
  out.values(walls_.history);
  out.values(walls_.touching);
  out.values(walls_.outside);
  out.value(walls_.touched);
  out.value(step_);
  out.value(driveStart_);
  out.value(primary_);
  out.value(maxOverlapRatio_);
  out.value(ledger_);
}

void World::loadState(ByteReader& in) {
  ParticleStore& p = particles_;
  if (in.value<int>() != p.size()) in.fail("holds another number of particles");
  for (Matrix3X* m : {&p.position, &p.velocity, &p.angularVelocity, &p.force, &p.torque}) {
    in.matrix(*m);
  }
  in.matrix(p.orientation);
  for (Eigen::VectorXd* v : {&p.radius, &p.mass, &p.invMass, &p.invInertia}) in.matrix(*v);
  in.values(p.species);
  in.values(p.id);
  const int n = p.size();
  for (const auto cols : {p.position.cols(), p.velocity.cols(), p.angularVelocity.cols(),
                          p.force.cols(), p.torque.cols(), p.orientation.cols(), p.mass.size(),
                          p.invMass.size(), p.invInertia.size()}) {
    if (cols != n) in.fail("holds particle columns of different lengths");
  }
  if (p.species.size() != static_cast<std::size_t>(n) || p.id.size() != p.species.size()) {
    in.fail("holds particle columns of different lengths");
  }
  neighbors_.load(in);
  in.values(walls_.history);
  in.values(walls_.touching);
  in.values(walls_.outside);
  walls_.touched = in.value<unsigned>();
  // The pushes of the saved step were summed already; the next evaluation writes those of the
  // slots it evaluates, and every other slot is apart.
  walls_.push.assign(static_cast<std::size_t>(6 * kPushDoubles * n), 0.0);
  if (walls_.history.size() != 6 * static_cast<std::size_t>(n) ||
      walls_.touching.size() != static_cast<std::size_t>(n) ||
      walls_.outside.size() != walls_.touching.size()) {
    in.fail("holds wall contacts of another number of particles");
  }
  step_ = in.value<long>();
  driveStart_ = in.value<long>();
  primary_ = in.value<PrimaryState>();
  maxOverlapRatio_ = in.value<double>();
  ledger_ = in.value<EnergyLedger>();
  partition();
}

}  // namespace granudamp

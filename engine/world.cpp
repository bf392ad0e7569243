#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "diagnostics.hpp"
#include "team.hpp"

namespace granudamp {

namespace {

// sphereMass with r^3 as three products: it rounds differently from pow(r, 3) for about 4
// radii in 10 (steel at 3 mm among them), and one bit changes a chaotic run, so it stays
// until results may change (branch wt-engine-sphere-mass makes this sphereMass).
double sphereMassForCoefficients(const Species& s) {
  return s.material.density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
}

ContactCoefficients contactCoefficients(const Scene& scene) {
  ContactCoefficients c;
  c.speciesCount = static_cast<int>(scene.species.size());
  c.pair.resize(static_cast<std::size_t>(c.speciesCount * c.speciesCount));
  c.wall.resize(static_cast<std::size_t>(c.speciesCount));
  for (int si = 0; si < c.speciesCount; ++si) {
    const Species& a = scene.species[si];
    const double massA = sphereMassForCoefficients(a);
    for (int sj = 0; sj < c.speciesCount; ++sj) {
      const Species& b = scene.species[sj];
      c.pair[si * c.speciesCount + sj] =
          makePairCoefficients(a.radius, massA, a.material, b.radius, sphereMassForCoefficients(b),
                               b.material, scene.contact, scene.contact.stiffnessParticle);
    }
    c.wall[si] = makePairCoefficients(a.radius, massA, a.material, kInfinite, kInfinite,
                                      scene.cavity.material, scene.contact,
                                      scene.contact.stiffnessWall);
  }
  return c;
}

}  // namespace

World::World(const Scene& scene, ParticleStore particles)
    : scene_(scene),
      particles_(std::move(particles)),
      coefficients_(contactCoefficients(scene)),
      model_(selectContactModel(scene.contact)),
      stages_(stageKernels(model_, scene.contact.precision)),
      rotation_(rotates(model_)),
      dt_(scene.time.step),
      signal_(driveSignal(scene.excitation)),
      team_(static_cast<std::size_t>(std::max(1, scene.threads))) {
  double maxRadius = 0.0;
  for (const Species& s : scene_.species) maxRadius = std::max(maxRadius, s.radius);
  const int n = particles_.size();
  walls_.history.assign(static_cast<std::size_t>(6 * n), ContactHistory{});
  walls_.push.assign(static_cast<std::size_t>(6 * kPushDoubles * n), 0.0);
  walls_.touching.assign(static_cast<std::size_t>(n), 0);
  walls_.outside.assign(static_cast<std::size_t>(n), 0);
  blockSums_.assign(static_cast<std::size_t>(ledgerBlocks(n)), DissipationSums{});
  if (n > 0) neighbors_.configure(scene_.cavity, maxRadius, scene_.skinRatio * maxRadius);
  load_.target = scene.excitation.mode == ExcitationMode::Force ? SignalTarget::Mass
                                                                 : SignalTarget::Support;
  // Gravity along the moving axis (a vertical drive): the spring holds the bed's weight.
  if (scene_.gravity.x() != 0.0) {
    for (int i = 0; i < n; ++i) load_.preload -= particles_.mass[i] * scene_.gravity.x();
  }
  refreshForces();
}

void World::setThreads(int threads) {
  team_.resize(static_cast<std::size_t>(std::max(1, threads)));
  partition();
}

void World::partition() {
  const int threads = static_cast<int>(team_.size());
  const int n = particles_.size();
  const std::vector<int>& offsets = neighbors_.offsets;
  bounds_.assign(threads + 1, n);
  bounds_[0] = 0;
  // Each thread's contact stages select into a buffer that holds all their candidates.
  const std::size_t candidates =
      std::max(neighbors_.neighbors.size(), 6 * static_cast<std::size_t>(n));
  for (ContactScratch& s : team_) {
    if (s.active.size() < candidates) s.active.resize(candidates);
    s.wallForceX.resize(static_cast<std::size_t>(n));
  }
  if (threads == 1 || static_cast<int>(offsets.size()) != n + 1) return;  // thread 0 owns all
  // Estimated cost, in ns of this machine's one-core step: a particle's own stages, a list
  // entry's distance test, a contact's law (gather, kernel, scatter; touching at the rebuild).
  constexpr long kParticleCost = 10, kEntryCost = 3, kContactCost = 25;
  const int blocks = ledgerBlocks(n);
  blockWork_.assign(static_cast<std::size_t>(blocks) + 1, 0);
  for (int b = 0; b < blocks; ++b) {
    const int begin = b * kLedgerBlock, end = std::min(n, begin + kLedgerBlock);
    long contacts = 0;
    for (int k = offsets[begin]; k < offsets[end]; ++k) contacts += neighbors_.touching[k];
    for (int i = begin; i < end; ++i) contacts += __builtin_popcount(walls_.touching[i]);
    blockWork_[b + 1] = blockWork_[b] + kParticleCost * (end - begin) +
                        kEntryCost * (offsets[end] - offsets[begin]) + kContactCost * contacts;
  }
  for (int t = 1; t < threads; ++t) {
    const long target = blockWork_[blocks] * t / threads;
    const auto block = std::lower_bound(blockWork_.begin(), blockWork_.end(), target) -
                       blockWork_.begin();
    bounds_[t] = std::max(bounds_[t - 1], std::min(n, static_cast<int>(block) * kLedgerBlock));
  }
}

template <class Stage>
void World::forEachShare(const Stage& f) const {
  onTeam(static_cast<int>(team_.size()), [&](int t) { f(t, bounds_[t], bounds_[t + 1]); });
}

void World::refreshForces() {
  // dt = 0: forces of the present state, without advancing springs or booking work.
  if (particles_.size() > 0) neighbors_.rebuild(particles_, primary_.position);
  partition();
  StepContext context = stepContext(0.0);
  contactForces(context);
  finish(0.0);
}

ActiveTerms World::activeTerms() const {
  const int n = particles_.size();
  ActiveTerms t;
  t.particleContacts = n > 1;
  t.wallContacts = n > 0;
  t.normalDamping = n > 0 && scene_.contact.alpha > 0.0;
  t.friction = n > 0 && scene_.contact.friction > 0.0;
  t.rotation = n > 0 && rotation_;
  t.gravity = n > 0 && scene_.gravity.squaredNorm() > 0.0;
  t.primary = scene_.excitation.mode != ExcitationMode::Prescribed;
  t.wallsTouched = walls_.touched;
  return t;
}

void World::setDrive(CavityDrive drive, double startPosition, double startVelocity,
                     const ModalStart& modes) {
  if (drive != CavityDrive::Coupled && (startPosition != 0.0 || startVelocity != 0.0)) {
    throw std::invalid_argument("only the coupled drive starts from a moving cavity");
  }
  // A prescribed cavity starts where its signal is (a random one's s(0) is not 0).
  if (drive == CavityDrive::Prescribed) startPosition = signal_.at(0.0);
  const double before = primary_.position;
  driveStart_ = step_;
  primary_ = startDrive(drive, load_, scene_.primary, signal_, startPosition, startVelocity, modes,
                        primary_.wallForceX);
  particles_.position.row(0).array() += primary_.position - before;
}

void World::shiftParticleVelocities(double dx) {
  if (dx != 0.0) particles_.velocity.row(0).array() += dx;
}

void World::step() {
  timer_.beginStep(step_);
  const double half = 0.5 * dt_;
  kickPrimary(primary_, scene_.primary, half);
  ++step_;
  moveCavity(primary_, scene_.primary, signal_, driveTime(), dt_);
  timer_.lap(&StageTimes::cavity);
  const bool moved = advance(half);
  timer_.lap(&StageTimes::advance);
  updateNeighbors(moved);
  timer_.lap(&StageTimes::neighbor);
  StepContext context = stepContext(dt_);
  contactForces(context);
  const CheckPoint at{primary_.drive == CavityDrive::Held, "contact forces", step_, driveTime()};
  checkPrimaryFinite(at, primary_, scene_.settingNames);
  maxOverlapRatio_ = std::max(maxOverlapRatio_, context.worst.ratio);
  const bool overlapped = overlapTooLarge(context, scene_);
  timer_.lap(&StageTimes::checks);
  // The particles' sums, their check, then the kick: a non-finite force has not yet spread to
  // the velocities and spins of the particles it touches, so the check can name the particle
  // it came from. A non-finite value is named before an overlap (an infinite position makes
  // an infinite overlap), and a step that stops on an overlap kicks nothing, so the
  // diagnosis sees the velocities the contact saw.
  if (!finish(overlapped ? 0.0 : half)) {
    checkParticlesFinite(at, particles_, rotation_, scene_.settingNames);
  }
  if (overlapped) checkOverlap(at, context, scene_);
  kickPrimary(primary_, scene_.primary, half);
  timer_.endStep(&StageTimes::finish);
}

StepContext World::stepContext(double dt) {
  return StepContext{dt,      scene_.gravity, particles_,    neighbors_,    walls_,
                     coefficients_,  scene_.cavity, primary_,      scene_.contact.slipVelocity,
                     ledger_, team_, bounds_, blockSums_, WorstOverlap{}, 0.0};
}

bool World::advance(double half) {
  ParticleStore& p = particles_;
  // A list made for other particles (or none) is rebuilt regardless: the test is not made.
  const bool listFits = !neighbors_.stale(p.position);
  const ParticleAdvance pass{p.force.data(),
                             p.torque.data(),
                             p.invMass.data(),
                             p.invInertia.data(),
                             p.velocity.data(),
                             p.angularVelocity.data(),
                             p.position.data(),
                             listFits ? neighbors_.positionAtBuild().data() : nullptr,
                             primary_.position - neighbors_.cavityXAtBuild(),
                             neighbors_.rebuildLimit(),
                             half,
                             dt_};
  forEachShare([&](int t, int begin, int end) { team_[t].flag = stages_.advance(pass, begin, end); });
  // For the eye only: every kOrientationInterval steps, turn by the current (half-step)
  // angular velocity over that interval; 1% of the step's cost instead of 15%.
  constexpr int kOrientationInterval = 8;
  if (trackOrientation_ && rotation_ && step_ % kOrientationInterval == 0) {
    rotateOrientations(kOrientationInterval * dt_);
  }
  return !listFits ||
         std::any_of(team_.begin(), team_.end(), [](const ContactScratch& s) { return s.flag; });
}

bool World::finish(double half) {
  ParticleStore& p = particles_;
  const ParticleFinish pass{p.mass.data(),
                            p.invMass.data(),
                            p.invInertia.data(),
                            p.radius.data(),
                            p.position.data(),
                            p.velocity.data(),
                            p.angularVelocity.data(),
                            p.force.data(),
                            p.torque.data(),
                            neighbors_.offsets.data(),
                            neighbors_.incomingOffsets.data(),
                            neighbors_.pushIncoming.data(),
                            neighbors_.push.data(),
                            walls_.touching.data(),
                            walls_.push.data(),
                            {scene_.gravity.x(), scene_.gravity.y(), scene_.gravity.z()},
                            half};
  forEachShare([&](int t, int begin, int end) { team_[t].flag = stages_.finish(pass, begin, end); });
  return std::all_of(team_.begin(), team_.end(), [](const ContactScratch& s) { return s.flag; });
}

void World::rotateOrientations(double interval) {
  for (int i = 0; i < particles_.size(); ++i) {
    const Vec3 w = particles_.angularVelocity.col(i);
    const double rate = w.norm();
    if (rate == 0.0) continue;
    const double half = 0.5 * rate * interval;
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(2.0 * half, w / rate));
    const auto q = particles_.orientation.col(i);
    Eigen::Quaterniond current(q[0], q[1], q[2], q[3]);
    current = (turn * current).normalized();  // lab-frame angular velocity: turn on the left
    particles_.orientation.col(i) << current.w(), current.x(), current.y(), current.z();
  }
}

void World::updateNeighbors(bool moved) {
  if (particles_.size() == 0 || !moved) return;
  const int interval = scene_.sortInterval;
  if (interval > 0 && particles_.size() >= kSortMinimum &&
      neighbors_.rebuildCount % interval == 0) {
    sortByCell();
  }
  neighbors_.rebuild(particles_, primary_.position);
  partition();
}

void World::contactForces(StepContext& context) {
  addPairContacts(model_, stages_, context);
  timer_.lap(&StageTimes::pairContacts);
  addWallContacts(model_, stages_, context);
  timer_.lap(&StageTimes::wallContacts);
  applyWallForce(primary_, scene_.primary, signal_, driveTime(), context.wallForceX, context.dt,
                 ledger_);
  timer_.lap(&StageTimes::primary);
}

long World::contactCount() const {
  long count = std::count(neighbors_.touching.begin(), neighbors_.touching.end(), 1);
  for (const unsigned char bits : walls_.touching) count += __builtin_popcount(bits);
  return count;
}

double World::bedVelocity() const {
  double momentum = 0.0, mass = 0.0;
  for (int i = 0; i < particles_.size(); ++i) {
    momentum += particles_.mass[i] * particles_.velocity(0, i);
    mass += particles_.mass[i];
  }
  return mass > 0.0 ? momentum / mass : 0.0;
}

int World::particlesOutside() const {
  return static_cast<int>(std::count(walls_.outside.begin(), walls_.outside.end(), 1));
}

EnergyState World::energyState() const {
  EnergyState e;
  const int n = particles_.size();
  const double shadow = dt_ * dt_ / 8.0;
  for (int i = 0; i < n; ++i) {
    const double m = particles_.mass[i];
    e.translational += 0.5 * m * particles_.velocity.col(i).squaredNorm() -
                       shadow * particles_.invMass[i] * particles_.force.col(i).squaredNorm();
    if (rotation_) {
      e.rotational += 0.5 / particles_.invInertia[i] *
                          particles_.angularVelocity.col(i).squaredNorm() -
                      shadow * particles_.invInertia[i] * particles_.torque.col(i).squaredNorm();
    }
    e.gravity -= m * scene_.gravity.dot(particles_.position.col(i));
  }
  for (int i = 0; i < n; ++i) addContactEnergy(i, e);
  addPrimaryEnergy(primary_, scene_.primary, dt_, e);
  return e;
}

// The elastic energy of particle i's contacts: with its neighbours j > i, then the walls.
void World::addContactEnergy(int i, EnergyState& e) const {
  const ParticleStore& p = particles_;
  for (int k = neighbors_.offsets[i]; k < neighbors_.offsets[i + 1]; ++k) {
    const int j = neighbors_.neighbors[k];
    const double delta =
        p.radius[i] + p.radius[j] - (p.position.col(j) - p.position.col(i)).norm();
    if (delta > 0.0) {
      e.normalElastic +=
          normalElasticEnergy(coefficients_.between(p.species[i], p.species[j]), delta);
    }
    e.tangentialElastic += neighbors_.history[k].springEnergy;
  }
  const double extent[3] = {scene_.cavity.length, scene_.cavity.height, scene_.cavity.width};
  Vec3 at = p.position.col(i);
  at.x() -= primary_.position;
  for (int wall = 0; wall < 6; ++wall) {
    const int axis = wall / 2;
    const double gap = wall % 2 == 1 ? extent[axis] - at[axis] : at[axis];
    const double delta = p.radius[i] - gap;
    if (delta > 0.0) {
      e.normalElastic += normalElasticEnergy(coefficients_.wall[p.species[i]], delta);
    }
    e.tangentialElastic += walls_.history[6 * i + wall].springEnergy;
  }
}

}  // namespace granudamp

#include "world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "simulation_error.hpp"

namespace granudamp {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point& mark) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - mark).count();
  mark = now;
  return s;
}

const char* const kWallNames[6] = {"left wall (x = 0)", "right wall (x = L)",
                                   "floor (y = 0)",     "ceiling (y = H)",
                                   "back wall (z = 0)", "front wall (z = W)"};

double sphereMass(const Species& s) {
  return s.material.density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

}  // namespace

SimulationError::SimulationError(Diagnosis d)
    : std::runtime_error("unstable simulation: " + d.quantity + " = " + formatNumber(d.value) +
                         " at " + d.where + ", step " + std::to_string(d.step) + " (t = " +
                         formatNumber(d.time) + " s), stage '" + d.stage + "'; " + d.advice),
      diagnosis_(std::move(d)) {}

World::World(const Scene& scene, ParticleStore particles)
    : scene_(scene),
      particles_(std::move(particles)),
      dt_(scene.time.step),
      omega_(2.0 * M_PI * scene.excitation.frequency) {
  const int speciesCount = static_cast<int>(scene_.species.size());
  pairCoeff_.resize(static_cast<std::size_t>(speciesCount * speciesCount));
  wallCoeff_.resize(static_cast<std::size_t>(speciesCount));
  double maxRadius = 0.0;
  for (int si = 0; si < speciesCount; ++si) {
    const Species& a = scene_.species[si];
    maxRadius = std::max(maxRadius, a.radius);
    for (int sj = 0; sj < speciesCount; ++sj) {
      const Species& b = scene_.species[sj];
      pairCoeff_[si * speciesCount + sj] =
          makePairCoefficients(a.radius, sphereMass(a), a.material, b.radius, sphereMass(b),
                               b.material, scene_.contact, scene_.contact.stiffnessParticle);
    }
    wallCoeff_[si] = makePairCoefficients(a.radius, sphereMass(a), a.material, kInfinite,
                                          kInfinite, scene_.cavity.material, scene_.contact,
                                          scene_.contact.stiffnessWall);
  }

  // Specialize the loop once: friction 0 means no tangential force and no rotation.
  const TangentialModel tangential =
      scene_.contact.friction > 0.0 ? scene_.contact.tangential : TangentialModel::None;
  const bool damping = scene_.contact.alpha > 0.0;
  rotation_ = tangential != TangentialModel::None && scene_.contact.rotation;
  switch (tangential) {
    case TangentialModel::None:
      model_ = selectModel<TangentialModel::None, false>(damping);
      break;
    case TangentialModel::Mindlin:
      model_ = rotation_ ? selectModel<TangentialModel::Mindlin, true>(damping)
                         : selectModel<TangentialModel::Mindlin, false>(damping);
      break;
    case TangentialModel::Sliding:
      model_ = rotation_ ? selectModel<TangentialModel::Sliding, true>(damping)
                         : selectModel<TangentialModel::Sliding, false>(damping);
      break;
  }

  const int n = particles_.size();
  wallHistory_.assign(static_cast<std::size_t>(6 * n), ContactHistory{});
  wallTouching_.assign(static_cast<std::size_t>(n), 0);
  outside_.assign(static_cast<std::size_t>(n), 0);
  if (n > 0) neighbors_.configure(scene_.cavity, maxRadius, scene_.skinRatio * maxRadius);
  refreshForces();
}

template <TangentialModel T, bool R>
World::AnyModel World::selectModel(bool damping) {
  return damping ? AnyModel{ContactModel<true, T, R>{}} : AnyModel{ContactModel<false, T, R>{}};
}

void World::refreshForces() {
  // dt = 0: forces of the present state, without advancing springs or booking work.
  if (particles_.size() > 0) neighbors_.rebuild(particles_, cavityX_);
  computeForces(0.0);
}

const PairCoefficients& World::pairCoefficients(int si, int sj) const {
  return pairCoeff_[si * static_cast<int>(scene_.species.size()) + sj];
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
  t.primary = scene_.excitation.mode == ExcitationMode::Base;
  t.wallsTouched = wallsTouched_;
  return t;
}

double World::excitation(double t) const {
  return scene_.excitation.amplitude * std::sin(omega_ * t);
}

void World::setDrive(CavityDrive drive, double startPosition, double startVelocity) {
  if (drive != CavityDrive::Coupled && (startPosition != 0.0 || startVelocity != 0.0)) {
    throw std::invalid_argument("only the coupled drive starts from a moving cavity");
  }
  particles_.position.row(0).array() += startPosition - cavityX_;
  drive_ = drive;
  driveStart_ = step_;
  cavityX_ = previousCavityX_ = startPosition;
  support_ = previousSupport_ = 0.0;
  cavityV_ = startVelocity;
  supportForce_ = damperForce_ = primaryForce_ = 0.0;
  if (drive == CavityDrive::Coupled) {
    // At t = 0 the support is at u = 0 moving at a w.
    const PrimarySystem& p = scene_.primary;
    damperForce_ = p.damping * (scene_.excitation.amplitude * omega_ - startVelocity);
    supportForce_ = damperForce_ - p.stiffness * startPosition;
    primaryForce_ = supportForce_ - wallForceX_;
  }
}

void World::step() {
  Clock::time_point mark = Clock::now();
  kick();
  times_.kick += secondsSince(mark);

  ++step_;
  particles_.position += dt_ * particles_.velocity;
  // For the eye only: every kOrientationInterval steps, turn by the current (half-step)
  // angular velocity over that interval; 1% of the step's cost instead of 15%.
  constexpr int kOrientationInterval = 8;
  if (trackOrientation_ && rotation_ && step_ % kOrientationInterval == 0) {
    rotateOrientations(kOrientationInterval * dt_);
  }
  moveCavity();
  times_.drift += secondsSince(mark);

  if (particles_.size() > 0 && neighbors_.needsRebuild(particles_.position, cavityX_)) {
    rebuildNeighbors();
  }
  times_.neighbor += secondsSince(mark);

  computeForces(dt_);  // times its own stages

  // Before the kick: a non-finite force has not yet spread to the velocities and spins of
  // the particles it touches, so the check can name the particle it came from.
  mark = Clock::now();
  checkState("contact forces");
  times_.checks += secondsSince(mark);
  mark = Clock::now();
  kick();
  times_.kick += secondsSince(mark);
}

void World::rebuildNeighbors() {
  const int interval = scene_.sortInterval;
  if (interval > 0 && particles_.size() >= kSortMinimum &&
      neighbors_.rebuildCount % interval == 0) {
    sortByCell();
  }
  neighbors_.rebuild(particles_, cavityX_);
}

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
  const std::vector<int>& order = neighbors_.cellOrder(particles_, cavityX_);
  const int n = particles_.size();
  newIndexOf_.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) newIndexOf_[order[k]] = k;
  ParticleStore& p = particles_;
  SortScratch& t = sortScratch_;
  for (Matrix3X* m : {&p.position, &p.velocity, &p.angularVelocity, &p.force, &p.torque}) {
    permuteColumns(*m, order, t.columns3);
  }
  permuteColumns(p.orientation, order, t.columns4);
  for (Eigen::VectorXd* v : {&p.radius, &p.mass, &p.invMass, &p.invInertia}) {
    permuteElements(*v, order, t.numbers);
  }
  permuteElements(p.species, order, t.integers);
  permuteElements(p.id, order, t.integers);
  permuteElements(wallHistory_, order, t.wallHistory, 6);
  permuteElements(wallTouching_, order, t.wallTouching);
  permuteElements(outside_, order, t.outside);
  neighbors_.renumber(newIndexOf_);
}

void World::kick() {
  const double half = 0.5 * dt_;
  particles_.velocity.noalias() += half * (particles_.force * particles_.invMass.asDiagonal());
  if (rotation_) {
    particles_.angularVelocity.noalias() +=
        half * (particles_.torque * particles_.invInertia.asDiagonal());
  }
  if (drive_ == CavityDrive::Coupled) cavityV_ += half * primaryForce_ / scene_.primary.mass;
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

void World::moveCavity() {
  previousCavityX_ = cavityX_;
  previousSupport_ = support_;
  const double t = driveTime();
  switch (drive_) {
    case CavityDrive::Held:
      break;
    case CavityDrive::Harmonic:
      cavityX_ = excitation(t);
      cavityV_ = (cavityX_ - previousCavityX_) / dt_;  // half step, consistent with the drift
      break;
    case CavityDrive::Coupled:
      cavityX_ += dt_ * cavityV_;
      support_ = excitation(t);
      break;
  }
}

void World::computeForces(double dt) {
  Clock::time_point mark = Clock::now();
  particles_.force.noalias() = scene_.gravity * particles_.mass.transpose();
  particles_.torque.setZero();
  stepMaxOverlap_ = 0.0;
  worstI_ = worstJ_ = -1;
  std::visit([&](auto model) { pairForces<decltype(model)>(dt); }, model_);
  times_.pairContacts += secondsSince(mark);
  std::visit([&](auto model) { wallForces<decltype(model)>(dt); }, model_);
  times_.wallContacts += secondsSince(mark);
  primaryForces(dt);
  times_.primary += secondsSince(mark);
}

template <class Model>
void World::pairForces(double dt) {
  const int n = particles_.size();
  const int speciesCount = static_cast<int>(scene_.species.size());
  const double slip = scene_.contact.slipVelocity;
  Matrix3X& force = particles_.force;
  Matrix3X& torque = particles_.torque;
  const Matrix3X& position = particles_.position;
  const Matrix3X& velocity = particles_.velocity;
  const Matrix3X& spin = particles_.angularVelocity;
  for (int i = 0; i < n; ++i) {
    const Vec3 pi = position.col(i);
    const Vec3 vi = velocity.col(i);
    const Vec3 wi = Model::kRotation ? Vec3(spin.col(i)) : Vec3::Zero();
    const double ri = particles_.radius[i];
    const PairCoefficients* row = &pairCoeff_[particles_.species[i] * speciesCount];
    Vec3 fi = Vec3::Zero();
    Vec3 ti = Vec3::Zero();
    for (int k = neighbors_.offsets[i]; k < neighbors_.offsets[i + 1]; ++k) {
      const int j = neighbors_.neighbors[k];
      const Vec3 d = position.col(j) - pi;
      const double rj = particles_.radius[j];
      const double reach = ri + rj;
      const double dist2 = d.squaredNorm();
      if (dist2 >= reach * reach && !neighbors_.touching[k]) continue;
      ContactHistory& h = neighbors_.history[k];
      const double dist = std::sqrt(dist2);
      const Vec3 normal = d / dist;
      Vec3 vRel = vi - velocity.col(j);
      if constexpr (Model::kRotation) {
        vRel += wi.cross(ri * normal) + Vec3(spin.col(j)).cross(rj * normal);
      }
      if (dist >= reach) {
        endContact<Model>(normal, vRel, dt, h, ledger_);
        neighbors_.touching[k] = 0;
        continue;
      }
      neighbors_.touching[k] = 1;
      const double delta = reach - dist;
      const ContactForce cf = evaluateContact<Model>(row[particles_.species[j]], slip, normal,
                                                     delta, vRel, dt, h, ledger_);
      fi += cf.force;
      force.col(j) -= cf.force;
      if constexpr (Model::kRotation) {
        const Vec3 arm = normal.cross(cf.tangential);  // eq. (11): r n x f_T, same sign on both
        ti += ri * arm;
        torque.col(j) += rj * arm;
      }
      const double smaller = std::min(ri, rj);
      if (delta > stepMaxOverlap_ * smaller) {  // a division only for a new worst contact
        stepMaxOverlap_ = delta / smaller;
        worstI_ = i;
        worstJ_ = j;
      }
    }
    force.col(i) += fi;
    if constexpr (Model::kRotation) torque.col(i) += ti;
  }
}

template <class Model>
void World::wallForces(double dt) {
  const int n = particles_.size();
  const double slip = scene_.contact.slipVelocity;
  const double extent[3] = {scene_.cavity.length, scene_.cavity.height, scene_.cavity.width};
  const Vec3 wallVelocity(cavityV_, 0.0, 0.0);  // half step, like the particles'
  double wallForceX = 0.0;
  for (int i = 0; i < n; ++i) {
    Vec3 p = particles_.position.col(i);
    p.x() -= cavityX_;
    const double r = particles_.radius[i];
    // Most particles touch no wall: one test instead of six.
    if (wallTouching_[i] == 0 && p.x() >= r && p.y() >= r && p.z() >= r &&
        p.x() <= extent[0] - r && p.y() <= extent[1] - r && p.z() <= extent[2] - r) {
      continue;
    }
    const Vec3 v = particles_.velocity.col(i) - wallVelocity;
    const Vec3 w = Model::kRotation ? Vec3(particles_.angularVelocity.col(i)) : Vec3::Zero();
    const PairCoefficients& coeff = wallCoeff_[particles_.species[i]];
    Vec3 f = Vec3::Zero();
    Vec3 tq = Vec3::Zero();
    unsigned char& touching = wallTouching_[i];
    for (int wall = 0; wall < 6; ++wall) {
      const int axis = wall / 2;
      const bool high = wall % 2 == 1;
      const double gap = high ? extent[axis] - p[axis] : p[axis];  // t in eq. (5)
      const unsigned char bit = static_cast<unsigned char>(1u << wall);
      if (gap >= r && !(touching & bit)) continue;
      ContactHistory& h = wallHistory_[6 * i + wall];
      Vec3 normal = Vec3::Zero();
      normal[axis] = high ? 1.0 : -1.0;
      Vec3 vRel = v;
      if constexpr (Model::kRotation) vRel += w.cross(r * normal);
      if (gap >= r) {
        endContact<Model>(normal, vRel, dt, h, ledger_);
        touching = static_cast<unsigned char>(touching & ~bit);
        continue;
      }
      touching |= bit;
      if (gap < 0.0) outside_[i] = 1;
      const double delta = r - gap;  // eq. (5)
      const ContactForce cf =
          evaluateContact<Model>(coeff, slip, normal, delta, vRel, dt, h, ledger_);
      f += cf.force;
      if constexpr (Model::kRotation) tq += r * normal.cross(cf.tangential);
      if (delta > stepMaxOverlap_ * r) {
        stepMaxOverlap_ = delta / r;
        worstI_ = i;
        worstJ_ = -(wall + 1);
      }
    }
    particles_.force.col(i) += f;
    if constexpr (Model::kRotation) particles_.torque.col(i) += tq;
    wallForceX += f.x();
    wallsTouched_ |= touching;
  }
  // The walls move only along x, so only the x force does work on the particles.
  if (dt > 0.0) ledger_.wallWork += 0.5 * (wallForceX_ + wallForceX) * (cavityX_ - previousCavityX_);
  wallForceX_ = wallForceX;
}

void World::primaryForces(double dt) {
  if (drive_ != CavityDrive::Coupled) {
    primaryForce_ = 0.0;
    return;
  }
  if (dt == 0.0) {  // a refresh: keep the forces of the last step, only the walls changed
    primaryForce_ = supportForce_ - wallForceX_;
    return;
  }
  const PrimarySystem& p = scene_.primary;
  const double du = support_ - previousSupport_;
  const double dx = cavityX_ - previousCavityX_;
  const double damper = p.damping * (du / dt - cavityV_);  // half-step velocities
  const double supportForce = p.stiffness * (support_ - cavityX_) + damper;
  ledger_.supportWork += 0.5 * (supportForce_ + supportForce) * du;
  ledger_.primaryDamping += 0.5 * (damperForce_ + damper) * (du - dx);
  supportForce_ = supportForce;
  damperForce_ = damper;
  primaryForce_ = supportForce - wallForceX_;  // F of eq. (1): the particles push the walls
}

void World::checkState(const char* stage) {
  const auto fail = [&](std::string where, std::string quantity, double value) {
    throw SimulationError(Diagnosis{phaseStage(stage), step_, driveTime(), std::move(where), std::move(quantity), value,
                                    "a non-finite value means the step is far too large or an "
                                    "input is degenerate; check time.step and the contact keys"});
  };
  if (!std::isfinite(cavityX_) || !std::isfinite(cavityV_) || !std::isfinite(primaryForce_)) {
    fail("primary", "primary displacement", cavityX_);
  }
  // Three sums find any NaN or infinity (before the overlaps: an infinite position makes an
  // infinite overlap): a non-finite velocity has made its position non-finite in the drift;
  // a spin shows only here until it touches something.
  const double sum = particles_.position.sum() + particles_.force.sum() +
                     (rotation_ ? particles_.angularVelocity.sum() : 0.0);
  if (!std::isfinite(sum)) {
    // It spreads to the forces of the particles it touches: name the particle whose own
    // state holds it first, then a force that went non-finite by itself.
    const struct {
      const Matrix3X& values;
      const char* quantity;
    } fields[] = {{particles_.position, "position"},
                  {particles_.angularVelocity, "angular velocity"},
                  {particles_.force, "force"}};
    for (const auto& field : fields) {
      for (int i = 0; i < particles_.size(); ++i) {
        if (!field.values.col(i).allFinite()) {
          fail("particle " + std::to_string(particles_.id[i]), field.quantity,
               field.values.col(i).norm());
        }
      }
    }
  }
  maxOverlapRatio_ = std::max(maxOverlapRatio_, stepMaxOverlap_);
  if (stepMaxOverlap_ > scene_.limits.maxOverlapRatio) failOverlap(stage);
}

void World::failOverlap(const char* stage) {
  const int i = worstI_;
  const Vec3 vi = particles_.velocity.col(i);
  std::string where = "contact " + std::to_string(particles_.id[i]) + "-";
  double approach = 0.0;
  const PairCoefficients* coeff = nullptr;
  if (worstJ_ >= 0) {
    const int j = worstJ_;
    where += std::to_string(particles_.id[j]);
    const Vec3 normal = (particles_.position.col(j) - particles_.position.col(i)).normalized();
    approach = std::abs((vi - particles_.velocity.col(j)).dot(normal));
    coeff = &pairCoefficients(particles_.species[i], particles_.species[j]);
  } else {
    const int wall = -worstJ_ - 1;
    where += kWallNames[wall];
    const int axis = wall / 2;
    approach = std::abs(vi[axis] - (axis == 0 ? cavityV_ : 0.0));
    coeff = &wallCoeff_[particles_.species[i]];
  }
  // The impact speed that makes this overlap in an elastic Hertz collision,
  // delta_max = (5 m v^2 / (4 kN))^(2/5), bounds the speed that caused it.
  const double radius = worstJ_ >= 0 ? std::min(particles_.radius[i], particles_.radius[worstJ_])
                                     : particles_.radius[i];
  const double delta = stepMaxOverlap_ * radius;
  const double speed = std::max(
      approach, std::sqrt(0.8 * coeff->kn * delta * delta * std::sqrt(delta) / coeff->effMass));
  const double contactTime = hertzContactTime(coeff->kn, coeff->effMass, speed);
  std::string advice = "an impact at about " + formatNumber(speed) + " m/s lasts " +
                       formatNumber(contactTime) + " s; ";
  if (dt_ > contactTime / 50.0) {
    advice += "time.step " + formatNumber(dt_) + " s should be at most " +
              formatNumber(contactTime / 50.0) + " s (contact time / 50)";
  } else {
    advice += "the step resolves it (" + formatNumber(contactTime / dt_) +
              " steps), so the contacts are too soft for it: raise the stiffness, lower the "
              "excitation, or raise limits.max_overlap_ratio (" +
              formatNumber(scene_.limits.maxOverlapRatio) + ")";
  }
  throw SimulationError(Diagnosis{phaseStage(stage), step_, driveTime(), where, "overlap / radius",
                                  stepMaxOverlap_, advice});
}

std::string World::phaseStage(const char* stage) const {
  return std::string(drive_ == CavityDrive::Held ? "settling" : "excitation") + ", " + stage;
}

long World::contactCount() const {
  long count = std::count(neighbors_.touching.begin(), neighbors_.touching.end(), 1);
  for (const unsigned char bits : wallTouching_) count += __builtin_popcount(bits);
  return count;
}

int World::particlesOutside() const {
  return static_cast<int>(std::count(outside_.begin(), outside_.end(), 1));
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
  for (int i = 0; i < n; ++i) {
    for (int k = neighbors_.offsets[i]; k < neighbors_.offsets[i + 1]; ++k) {
      const int j = neighbors_.neighbors[k];
      const double delta = particles_.radius[i] + particles_.radius[j] -
                           (particles_.position.col(j) - particles_.position.col(i)).norm();
      if (delta > 0.0) {
        e.normalElastic += normalElasticEnergy(
            pairCoefficients(particles_.species[i], particles_.species[j]), delta);
      }
      e.tangentialElastic += neighbors_.history[k].springEnergy;
    }
    const double extent[3] = {scene_.cavity.length, scene_.cavity.height, scene_.cavity.width};
    Vec3 p = particles_.position.col(i);
    p.x() -= cavityX_;
    for (int wall = 0; wall < 6; ++wall) {
      const int axis = wall / 2;
      const double gap = wall % 2 == 1 ? extent[axis] - p[axis] : p[axis];
      const double delta = particles_.radius[i] - gap;
      if (delta > 0.0) {
        e.normalElastic += normalElasticEnergy(wallCoeff_[particles_.species[i]], delta);
      }
      e.tangentialElastic += wallHistory_[6 * i + wall].springEnergy;
    }
  }
  if (drive_ == CavityDrive::Coupled) {
    const PrimarySystem& p = scene_.primary;
    e.primaryKinetic = 0.5 * p.mass * cavityV_ * cavityV_ -
                       shadow * primaryForce_ * primaryForce_ / p.mass;
    e.primarySpring = 0.5 * p.stiffness * (cavityX_ - support_) * (cavityX_ - support_);
  }
  return e;
}

}  // namespace granudamp

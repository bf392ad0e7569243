#include "diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cavity_walls.hpp"
#include "contact_law.hpp"
#include "drive_frame.hpp"
#include "number_format.hpp"

namespace granudamp {

namespace {

// Four significant digits: enough to act on, short enough to read.
std::string formatNumber(double v) { return formatValue(v, 4); }

std::string phaseStage(const CheckPoint& at) {
  return std::string(at.settling ? "settling" : "excitation") + ", " + at.stage;
}

[[noreturn]] void failNonFinite(const CheckPoint& at, std::string where, std::string quantity,
                                double value, const SettingNames& names) {
  Diagnosis d{phaseStage(at), at.step, at.time, std::move(where), std::move(quantity), value,
              "", Remedy{}};
  d.advice = describeRemedy(d.remedy, names);
  throw SimulationError(std::move(d));
}

// The worst contact's name, approach speed and coefficients.
struct WorstContact {
  std::string where;
  double approach = 0.0;  // m/s, along the normal
  const PairCoefficients* coefficients = nullptr;
  double radius = 0.0;  // m, the overlap's reference radius
};

// Walls are named in the user's frame (a vertical drive's engine -x wall is the floor).
WorstContact describeWorst(const WorstOverlap& worst, const ParticleStore& p,
                           const ContactCoefficients& coefficients, double cavityVelocity,
                           const DriveFrame& frame) {
  const int i = worst.i;
  const Vec3 vi = p.velocity.col(i);
  WorstContact c;
  c.where = "contact " + std::to_string(p.id[i]) + "-";
  if (worst.j >= 0) {
    const int j = worst.j;
    c.where += std::to_string(p.id[j]);
    const Vec3 normal = (p.position.col(j) - p.position.col(i)).normalized();
    c.approach = std::abs((vi - p.velocity.col(j)).dot(normal));
    c.coefficients = &coefficients.between(p.species[i], p.species[j]);
    c.radius = std::min(p.radius[i], p.radius[j]);
  } else {
    const int wall = -worst.j - 1;
    c.where += kCavityWalls[frame.wall(wall)].name;
    const int axis = wall / 2;
    c.approach = std::abs(vi[axis] - (axis == 0 ? cavityVelocity : 0.0));
    c.coefficients = &coefficients.wall[p.species[i]];
    c.radius = p.radius[i];
  }
  return c;
}

// Whether particles [begin, end) hold only finite positions, forces (and spins).
bool particlesFinite(const ParticleStore& particles, bool rotation, int begin, int end) {
  // Three sums find any NaN or infinity (before the overlaps: an infinite position makes an
  // infinite overlap): a non-finite velocity has made its position non-finite in the drift;
  // a spin shows only here until it touches something.
  const int count = end - begin;
  const double sum = particles.position.middleCols(begin, count).sum() +
                     particles.force.middleCols(begin, count).sum() +
                     (rotation ? particles.angularVelocity.middleCols(begin, count).sum() : 0.0);
  return std::isfinite(sum);
}

}  // namespace

SimulationError::SimulationError(Diagnosis d)
    : std::runtime_error("unstable simulation: " + d.quantity + " = " + formatNumber(d.value) +
                         " at " + d.where + ", step " + std::to_string(d.step) + " (t = " +
                         formatNumber(d.time) + " s), stage '" + d.stage + "'; " + d.advice),
      diagnosis_(std::move(d)) {}

std::string describeRemedy(const Remedy& r, const SettingNames& names) {
  switch (r.kind) {
    case Remedy::Kind::CheckInputs:
      return std::string("a non-finite value means the step is far too large or an input is "
                         "degenerate; check ") +
             names.timeStep + " and " + names.contact;
    case Remedy::Kind::ShortenStep:
      return "an impact at about " + formatNumber(r.impactSpeed) + " m/s lasts " +
             formatNumber(r.contactTime) + " s; " + names.timeStep + " " +
             formatNumber(r.timeStep) + " s should be at most " + formatNumber(r.maxStep) +
             " s (contact time / 50)";
    case Remedy::Kind::SoftContacts:
      break;
  }
  return "an impact at about " + formatNumber(r.impactSpeed) + " m/s lasts " +
         formatNumber(r.contactTime) + " s; the step resolves it (" +
         formatNumber(r.contactTime / r.timeStep) +
         " steps), so the contacts are too soft for it: raise the stiffness, lower the "
         "excitation, or raise " +
         names.overlapLimit + " (" + formatNumber(r.overlapLimit) + ")";
}

void checkPrimaryFinite(const CheckPoint& at, const PrimaryState& primary,
                        const SettingNames& names) {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!std::isfinite(primary.position) || !std::isfinite(primary.velocity) ||
      !std::isfinite(primary.force) ||
      !std::all_of(primary.modeForce.begin(), primary.modeForce.end(), finite)) {
    failNonFinite(at, "primary", "primary displacement", primary.position, names);
  }
}

void checkParticlesFinite(const CheckPoint& at, const ParticleStore& particles, bool rotation,
                          const SettingNames& names) {
  if (particlesFinite(particles, rotation, 0, particles.size())) return;
  // It spreads to the forces of the particles it touches: name the particle whose own
  // state holds it first, then a force that went non-finite by itself.
  const struct {
    const Matrix3X& values;
    const char* quantity;
  } fields[] = {{particles.position, "position"},
                {particles.angularVelocity, "angular velocity"},
                {particles.force, "force"}};
  for (const auto& field : fields) {
    for (int i = 0; i < particles.size(); ++i) {
      if (!field.values.col(i).allFinite()) {
        failNonFinite(at, "particle " + std::to_string(particles.id[i]), field.quantity,
                      field.values.col(i).norm(), names);
      }
    }
  }
}

void checkOverlap(const CheckPoint& at, const StepContext& context, const Scene& scene) {
  if (!overlapTooLarge(context, scene)) return;
  const WorstOverlap& worst = context.worst;
  const DriveFrame frame = DriveFrame::ofEngineScene(scene);
  const WorstContact c = describeWorst(worst, context.particles, context.coefficients,
                                       context.primary.velocity, frame);
  // The impact speed that makes this overlap in an elastic Hertz collision,
  // delta_max = (5 m v^2 / (4 kN))^(2/5), bounds the speed that caused it.
  const double delta = worst.ratio * c.radius;
  const double kn = c.coefficients->kn, effMass = c.coefficients->effMass;
  Remedy r;
  r.impactSpeed =
      std::max(c.approach, std::sqrt(0.8 * kn * delta * delta * std::sqrt(delta) / effMass));
  r.contactTime = hertzContactTime(kn, effMass, r.impactSpeed);
  r.timeStep = scene.time.step;
  r.maxStep = r.contactTime / 50.0;
  r.overlapLimit = scene.limits.maxOverlapRatio;
  r.kind = r.timeStep > r.maxStep ? Remedy::Kind::ShortenStep : Remedy::Kind::SoftContacts;
  Diagnosis d{phaseStage(at), at.step, at.time, c.where, "overlap / radius", worst.ratio, "", r};
  d.advice = describeRemedy(r, scene.settingNames);
  throw SimulationError(std::move(d));
}

}  // namespace granudamp

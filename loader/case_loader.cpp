#include "case_loader.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>

#include "case_reader.hpp"
#include "case_schema.hpp"
#include "excitation_loader.hpp"
#include "contact_law.hpp"
#include "drive_frame.hpp"
#include "material_library.hpp"
#include "placement.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

Material materialFrom(const json& v) {
  if (v.is_string()) return *findMaterial(v.get<std::string>());
  return Material{v.at("density").get<double>(), v.at("youngs_modulus").get<double>(),
                  v.at("poisson_ratio").get<double>()};
}

// Every key against the schema; the keys of a pair of alternatives exclude each other.
void checkKeys(const json& document, Validator& v) {
  if (!document.is_object()) {
    v.fail("", "a case must be a JSON object, got " + shownValue(document));
    v.throwIfFailed();
  }
  v.checkObject(document, "");
  for (const KeySpec& k : caseSchema()) {
    if (k.fallbackWithoutAlternative.is_null()) continue;  // only the first key of a pair
    if (findPath(document, k.path) && findPath(document, k.alternative)) {
      const std::size_t dot = k.path.rfind('.');
      v.fail(k.path.substr(0, dot), "give either " + k.path.substr(dot + 1) + " or " +
                                        k.alternative.substr(k.alternative.rfind('.') + 1) +
                                        ", not both");
    }
  }
  v.throwIfFailed();
}

// The first mode's keys, which primary.modes replaces.
constexpr const char* kFirstModeKeys[] = {"primary.mass", "primary.stiffness", "primary.damping"};

bool replacedByModes(const json& document, const std::string& path) {
  return findPath(document, "primary.modes") &&
         std::find(std::begin(kFirstModeKeys), std::end(kFirstModeKeys), path) !=
             std::end(kFirstModeKeys);
}

// The case with every default of the schema filled in (material sub-keys come with objects).
json withDefaults(const json& document) {
  json resolved = document;
  const auto missing = [&](const std::string& path) { return findPath(resolved, path) == nullptr; };
  for (const KeySpec& k : caseSchema()) {
    if (k.path.find(".material.") != std::string::npos || replacedByModes(document, k.path)) {
      continue;
    }
    if (!k.fallback.is_null() && missing(k.path)) {
      *locateKey(resolved, k.path, true) = k.fallback;
    }
    if (!k.fallbackWithoutAlternative.is_null() && missing(k.path) && missing(k.alternative)) {
      *locateKey(resolved, k.path, true) = k.fallbackWithoutAlternative;
    }
  }
  // Not a number of its own: the window follows the duration.
  if (missing("time.window")) {
    *locateKey(resolved, "time.window", true) =
        findPath(resolved, "time.duration")->get<double>() / 2.0;
  }
  return resolved;
}

enum class Bound { Positive, NonNegative, Any };

// A member of mode `at` that must be a finite number within `bound`; nullopt after saying why
// not.
std::optional<double> modeNumber(const json& mode, const std::string& at, const char* name,
                                 const char* rule, Bound bound, Validator& v) {
  if (!mode.contains(name)) {
    v.fail(at + "." + name, std::string("missing: a mode needs ") + rule);
    return std::nullopt;
  }
  const json& value = mode[name];
  const bool number = value.is_number() && std::isfinite(value.get<double>());
  if (!number || (bound == Bound::Positive && value.get<double>() <= 0.0) ||
      (bound == Bound::NonNegative && value.get<double>() < 0.0)) {
    v.fail(at + "." + name, std::string("must be ") + rule, value);
    return std::nullopt;
  }
  return value.get<double>();
}

// One of primary.modes (docs/structures.md).
StructureMode readMode(const json& m, const std::string& at, Validator& v) {
  StructureMode mode;
  if (!m.is_object()) {
    v.fail(at, "must be an object {mass, stiffness, damping or damping_ratio, shape, "
               "participation}", m);
    return mode;
  }
  for (const auto& [key, value] : m.items()) {
    if (key != "mass" && key != "stiffness" && key != "damping" && key != "damping_ratio" &&
        key != "shape" && key != "participation") {
      v.fail(at + "." + key, "unknown key; a mode has mass, stiffness, damping or "
                             "damping_ratio, shape, participation");
    }
  }
  mode.mass = modeNumber(m, at, "mass", "a modal mass > 0 (kg)", Bound::Positive, v).value_or(1.0);
  mode.stiffness = modeNumber(m, at, "stiffness", "a modal stiffness > 0 (N/m)",
                              Bound::Positive, v)
                       .value_or(1.0);
  const bool byRatio = m.contains("damping_ratio");
  if (byRatio && m.contains("damping")) {
    v.fail(at, "give either damping or damping_ratio, not both");
  } else if (byRatio) {
    const auto zeta =
        modeNumber(m, at, "damping_ratio", "a damping ratio >= 0", Bound::NonNegative, v);
    mode.damping = 2.0 * zeta.value_or(0.0) * std::sqrt(mode.stiffness * mode.mass);
  } else {
    mode.damping = modeNumber(m, at, "damping", "a damping >= 0 (N s/m), or damping_ratio",
                              Bound::NonNegative, v)
                       .value_or(0.0);
  }
  mode.shape =
      modeNumber(m, at, "shape", "its shape at the cavity (a number)", Bound::Any, v).value_or(1.0);
  mode.participation = modeNumber(m, at, "participation", "its participation (a number)",
                                  Bound::Any, v)
                           .value_or(1.0);
  return mode;
}

// primary.modes in place of primary.mass, stiffness, damping (the first mode).
void readModes(const json& document, const json& list, PrimarySystem& p, Validator& v) {
  for (const char* replaced : kFirstModeKeys) {
    if (findPath(document, replaced)) {
      v.fail(replaced, "is the first mode's, which primary.modes gives: give one or the other");
    }
  }
  if (!list.is_array() || list.empty() || list.size() > static_cast<std::size_t>(kMaxModes)) {
    v.fail("primary.modes", "must be a list of 1 to " + std::to_string(kMaxModes) + " modes",
           list);
    return;
  }
  std::vector<StructureMode> modes;
  for (std::size_t i = 0; i < list.size(); ++i) {
    modes.push_back(readMode(list[i], "primary.modes." + std::to_string(i), v));
  }
  if (std::all_of(modes.begin(), modes.end(),
                  [](const StructureMode& m) { return m.shape == 0.0; })) {
    v.fail("primary.modes", "every mode's shape is 0: the cavity is at a node of every mode");
  }
  static_cast<StructureMode&>(p) = modes.front();
  p.moreModes.assign(modes.begin() + 1, modes.end());
}

void readSystem(const json& document, const CaseReader& r, Scene& s, Validator& v) {
  if (r.has("primary.modes")) {
    readModes(document, r.get("primary.modes"), s.primary, v);
  } else {
    s.primary.mass = r.number("primary.mass");
    s.primary.stiffness = r.number("primary.stiffness");
    s.primary.damping = r.number("primary.damping");
  }
  readExcitation(document, r, s, v);
  if (!s.primary.moreModes.empty() && s.excitation.mode == ExcitationMode::Free) {
    v.fail("primary.modes", "has " + std::to_string(modeCount(s.primary)) +
                                " modes: a free decay of several modes is not supported (a "
                                "free decay releases one primary)");
  }
  s.cavity = CavityGeometry{r.number("cavity.length"), r.number("cavity.height"),
                            r.number("cavity.width"), materialFrom(r.get("cavity.material"))};
  s.seed = r.get("particles.seed").get<std::uint64_t>();
  s.gravity = Vec3(0.0, -r.number("gravity"), 0.0);
  s.skinRatio = r.number("neighbor.skin_ratio");
  s.sortInterval = r.get("neighbor.sort_interval").get<int>();
  s.limits.maxOverlapRatio = r.number("limits.max_overlap_ratio");
  // A diagnosis names what to change by the case keys that set it.
  s.settingNames = SettingNames{"time.step", "limits.max_overlap_ratio", "the contact keys"};
  s.time.settle = r.number("time.settle");
  s.time.duration = r.number("time.duration");
  s.time.window = r.number("time.window");
}

// The one species; a mass ratio becomes a count (a count above the limit stops here).
void readParticles(const CaseReader& r, LoadedCase& out, Validator& v) {
  Species species;
  DerivedValues& d = out.derived;
  species.radius = r.number("particles.radius");
  species.material = materialFrom(r.get("particles.material"));
  d.particleMass = sphereMass(species);
  if (r.has("particles.mass_ratio")) {
    const double count =
        std::round(r.number("particles.mass_ratio") * out.scene.primary.mass / d.particleMass);
    if (count > 100000) {
      v.fail("particles.mass_ratio",
             "gives " + formatValue(count) + " particles, above the limit of 100000");
      v.throwIfFailed();
    }
    species.count = static_cast<int>(count);
  } else {
    species.count = r.get("particles.count").get<int>();
  }
  d.particleCount = species.count;
  d.massRatio = species.count * d.particleMass / out.scene.primary.mass;
  out.scene.species = {species};
}

void readContact(const CaseReader& r, Scene& s, DerivedValues& d, Validator& v) {
  ContactSettings& c = s.contact;
  c.friction = r.number("contact.friction");
  if (r.has("contact.restitution")) {
    d.restitution = r.number("contact.restitution");
    c.alpha = alphaFromRestitution(d.restitution);
    const double maxAlpha = findKey("contact.alpha")->max.value();
    if (c.alpha > maxAlpha) {
      v.fail("contact.restitution",
             "implies alpha = " + formatValue(c.alpha) + ", above the limit " +
                 formatValue(maxAlpha) +
                 " (restitution must be >= " + formatValue(restitutionFromAlpha(maxAlpha)) +
                 "), got " + formatValue(d.restitution));
    }
  } else {
    c.alpha = r.number("contact.alpha");
    d.restitution = restitutionFromAlpha(c.alpha);
  }
  d.alpha = c.alpha;
  if (r.has("contact.stiffness_particle"))
    c.stiffnessParticle = r.number("contact.stiffness_particle");
  if (r.has("contact.stiffness_wall")) c.stiffnessWall = r.number("contact.stiffness_wall");
  c.stiffnessScale = r.number("contact.stiffness_scale");
  c.tangential = valueNamed(kTangentialModels, r.get("contact.tangential").get<std::string>());
  c.slipVelocity = r.number("contact.slip_velocity");
  c.rotation = r.get("contact.rotation").get<bool>();
  c.slipSpringLessDashpot =
      valueNamed(kSlipSprings, r.get("contact.slip_spring").get<std::string>());
  c.precision = valueNamed(kForcePrecisions, r.get("contact.precision").get<std::string>());
}

// The particles fit in the cavity; the measurement window fits in the excited time.
void checkFit(const json& document, const CaseReader& r, LoadedCase& out, Validator& v) {
  const Scene& s = out.scene;
  const Species& species = s.species.front();
  const double diameter = 2.0 * species.radius;
  if (diameter >= std::min({s.cavity.length, s.cavity.height, s.cavity.width})) {
    v.fail("particles.radius", "a particle of diameter " + formatValue(diameter) +
                                   " m does not fit in the " + formatValue(s.cavity.length) +
                                   " x " + formatValue(s.cavity.height) + " x " +
                                   formatValue(s.cavity.width) + " m cavity");
  } else {
    out.derived.placementCapacity = placementCapacity(s.cavity, species.radius);
    if (species.count > out.derived.placementCapacity) {
      v.fail(r.has("particles.mass_ratio") ? "particles.mass_ratio" : "particles.count",
             formatValue(species.count) + " particles of radius " + formatValue(species.radius) +
                 " m do not fit: the placement lattice holds " +
                 std::to_string(out.derived.placementCapacity));
    }
  }
  const double period = 1.0 / referenceFrequency(s);
  if (s.time.window > s.time.duration) {
    v.fail("time.window", "must not exceed time.duration (" + formatValue(s.time.duration) +
                              " s), got " + formatValue(s.time.window));
  } else if (s.time.window / period < 1.0 - 1e-9) {
    if (findPath(document, "time.window")) {
      v.fail("time.window", "must hold at least one excitation period (" + formatValue(period) +
                                " s), got " + formatValue(s.time.window));
    } else {
      v.fail("time.duration",
             "half of it (the default time.window) must hold at least one "
             "excitation period (" +
                 formatValue(period) + " s), got " + formatValue(s.time.duration));
    }
  }
}

// The time step against the shortest Hertz contact time at the largest impact speed.
void resolveTimeStep(const CaseReader& r, LoadedCase& out, Validator& v) {
  Scene& s = out.scene;
  DerivedValues& d = out.derived;
  const Species& species = s.species.front();
  const double period = 1.0 / fastestFrequency(s);
  const double impactSpeed = r.number("time.impact_speed");
  const PairCoefficients pair = makePairCoefficients(
      species.radius, d.particleMass, species.material, species.radius, d.particleMass,
      species.material, s.contact, s.contact.stiffnessParticle);
  const PairCoefficients wall =
      makePairCoefficients(species.radius, d.particleMass, species.material, kInfinite, kInfinite,
                           s.cavity.material, s.contact, s.contact.stiffnessWall);
  d.stiffnessParticle = pair.kn;
  d.stiffnessWall = wall.kn;
  d.contactTime = std::min(hertzContactTime(pair.kn, pair.effMass, impactSpeed),
                           hertzContactTime(wall.kn, wall.effMass, impactSpeed));
  d.stepLimit = d.contactTime / 10.0;
  if (r.get("time.step").is_string()) {
    d.timeStep = d.contactTime / r.number("time.steps_per_contact");
  } else {
    d.timeStep = r.number("time.step");
    if (d.timeStep > d.stepLimit && species.count > 0) {
      v.fail("time.step", "must be at most " + formatValue(d.stepLimit) +
                              " s (10 steps per Hertz contact time, " + formatValue(d.contactTime) +
                              " s at time.impact_speed " + formatValue(impactSpeed) + " m/s); " +
                              formatValue(d.contactTime / 50.0) +
                              " s (50 steps) is accurate, or use \"auto\"; got " +
                              formatValue(d.timeStep));
    }
  }
  if (d.timeStep > period / 20.0) {
    v.fail("time.step", "must be at most 1/20 of the drive's shortest period (" +
                            formatValue(period / 20.0) + " s), got " + formatValue(d.timeStep));
  }
  const double steps = (s.time.settle + s.time.duration) / d.timeStep;
  if (steps > 1e11) {
    v.fail("time.step", "makes " + formatValue(steps) +
                            " steps over time.settle + "
                            "time.duration, above the limit of 1e11, got " +
                            formatValue(d.timeStep));
  }
  s.time.step = d.timeStep;
}

void readOutput(const CaseReader& r, LoadedCase& out, Validator& v) {
  const double period = 1.0 / referenceFrequency(out.scene);
  const double timeStep = out.derived.timeStep;
  OutputSettings& o = out.output;
  o.render = r.get("output.render.enabled").get<bool>();
  o.trajectory = o.render || r.get("output.trajectory.enabled").get<bool>();
  const bool byInterval = r.has("output.trajectory.interval");
  o.frameInterval = byInterval ? r.number("output.trajectory.interval")
                               : period / r.number("output.trajectory.frames_per_period");
  o.span = std::min(r.number("output.trajectory.periods") * period, out.scene.time.duration);
  const char* frameKey =
      byInterval ? "output.trajectory.interval" : "output.trajectory.frames_per_period";
  if (o.trajectory && o.frameInterval > o.span) {
    v.fail(frameKey, "frames are " + formatValue(o.frameInterval) +
                         " s apart, longer than the recorded span (" + formatValue(o.span) +
                         " s, output.trajectory.periods or time.duration)");
  }
  if (o.trajectory && o.frameInterval < timeStep) {
    v.fail(frameKey, "frames would be closer than one time step (" + formatValue(timeStep) + " s)");
  }
  // The time series: every 1/48 of a period unless given, rounded to whole steps there; a
  // random drive's at least 10 a period of its band's top (its spectra's sampling).
  const Excitation& e = out.scene.excitation;
  const double fastest = e.signal == SignalKind::Random ? 1.0 / (10.0 * e.random.fHigh) : period;
  const json series = r.has("output.timeseries.interval") ? r.get("output.timeseries.interval")
                                                          : json(std::min(period / 48.0, fastest));
  o.seriesInterval = series.is_number() ? series.get<double>() : 0.0;
  out.scene.excitation.random.sampleInterval = o.seriesInterval;
  if (o.seriesInterval > 0.0 && o.seriesInterval < timeStep) {
    v.fail("output.timeseries.interval",
           "rows would be closer than one time step (" + formatValue(timeStep) + " s)");
  }
  const json checkpoint = r.has("output.checkpoint.interval")
                             ? r.get("output.checkpoint.interval")
                             : json(kDefaultCheckpointInterval);
  o.checkpointInterval = checkpoint.is_number() ? checkpoint.get<double>() : 0.0;
  if (o.checkpointInterval > 0.0 && o.checkpointInterval < timeStep) {
    v.fail("output.checkpoint.interval",
           "checkpoints would be closer than one time step (" + formatValue(timeStep) + " s)");
  }
  RenderSettings& rs = o.rendering;
  rs.view = valueNamed(kViews, r.get("output.render.view").get<std::string>());
  rs.width = r.get("output.render.width").get<int>();
  rs.height = r.get("output.render.height").get<int>();
  rs.colour = valueNamed(kColours, r.get("output.render.colour").get<std::string>());
  rs.speedMax = r.has("output.render.speed_max") ? r.number("output.render.speed_max") : 0.0;
  rs.contactSheet = r.get("output.render.contact_sheet").get<bool>();
  rs.vtk = r.get("output.render.vtk").get<bool>();
  rs.video = r.get("output.render.video").get<bool>();
  rs.marks = r.get("output.render.marks").get<bool>();
}

}  // namespace

LoadedCase resolveCase(const json& document, const std::string& source) {
  Validator v(caseSchema(), source);
  checkKeys(document, v);
  json resolved = withDefaults(document);
  const CaseReader r(resolved);
  LoadedCase out;
  out.source = source;
  readSystem(document, r, out.scene, v);
  readParticles(r, out, v);
  readContact(r, out.scene, out.derived, v);
  checkFit(document, r, out, v);
  resolveTimeStep(r, out, v);
  readOutput(r, out, v);
  checkExcitation(out, v);
  v.throwIfFailed();
  out.resolved = std::move(resolved);
  return out;
}

LoadedCase loadCase(const std::string& path, const std::vector<std::string>& overrides) {
  json document = readJsonFile(path);
  std::vector<std::string> problems;
  for (const std::string& assignment : overrides) {
    try {
      applyOverride(document, assignment, path);
    } catch (const CaseError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw CaseError(problems);
  return resolveCase(document, path);
}

json derivedToJson(const DerivedValues& d) {
  return json{{"particle_count", d.particleCount},
              {"particle_mass", d.particleMass},
              {"mass_ratio", d.massRatio},
              {"alpha", d.alpha},
              {"restitution", d.restitution},
              {"stiffness_particle", d.stiffnessParticle},
              {"stiffness_wall", d.stiffnessWall},
              {"contact_time", d.contactTime},
              {"step_limit", d.stepLimit},
              {"time_step", d.timeStep},
              {"placement_capacity", d.placementCapacity}};
}

}  // namespace granudamp

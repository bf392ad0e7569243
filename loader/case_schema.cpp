#include "case_schema.hpp"

#include "validator.hpp"

namespace granudamp {

namespace {

// The particle count when neither particles.count nor particles.mass_ratio is given (the
// engine's Species has no count of its own to read).
constexpr int kDefaultCount = 200;

std::vector<KeySpec> materialKeys(const std::string& base) {
  // Required members of a material object: no defaults.
  return {
      optionalNumberKey(base + ".density", "kg/m^3", "density", 0.0, true),
      optionalNumberKey(base + ".youngs_modulus", "Pa", "Young's modulus E", 0.0, true),
      withMax(optionalNumberKey(base + ".poisson_ratio", "-", "Poisson ratio nu", -1.0, true), 0.5,
              true),
  };
}

// A positive interval or false; the default is the loader's (it depends on other keys, or
// stays out of the resolved case, which keys the study cache).
KeySpec intervalOrFalseKey(const char* path, const char* description) {
  KeySpec k{path, KeyType::NumberOrFalse, nullptr, "s", description};
  k.min = 0.0;
  k.minExclusive = true;
  return k;
}

KeySpec& row(std::vector<KeySpec>& table, const std::string& path) {
  for (KeySpec& k : table) {
    if (k.path == path) return k;
  }
  throw std::logic_error("no schema row " + path);
}

// Two keys that exclude each other; `fallback` (the first key's) applies when neither is given.
void pairAlternatives(std::vector<KeySpec>& table, const std::string& first,
                      const std::string& second, const nlohmann::json& fallback) {
  row(table, first).alternative = second;
  row(table, first).fallbackWithoutAlternative = fallback;
  row(table, second).alternative = first;
}

// The drive: its axis, mode and signal (docs/excitations.md).
std::vector<KeySpec> excitationKeys(const Scene& scene) {
  return {
      optionalNumberKey("primary.initial_displacement", "m",
                        "free decay: where M is released, from its static equilibrium", -1e300,
                        false),
      optionalNumberKey("primary.initial_velocity", "m/s",
                        "free decay: M's velocity at release (default 0)", -1e300, false),
      choiceKey("excitation.mode", nameOf(kExcitationModes, scene.excitation.mode),
                choiceNames(kExcitationModes),
                "base: support u = s(t) drives M (eq. 1); prescribed: the cavity follows "
                "X = s(t); force: F = s(t) on M, the support fixed; free: M released from "
                "primary.initial_displacement, no drive"),
      choiceKey("excitation.direction", nameOf(kDriveDirections, scene.excitation.direction),
                choiceNames(kDriveDirections),
                "horizontal: along x and L (the paper's); vertical: along y, H and gravity, x "
                "from the static equilibrium"),
      choiceKey("excitation.signal", nameOf(kSignalKinds, scene.excitation.signal),
                choiceNames(kSignalKinds),
                "harmonic: s = a sin(wt) (or F0 sin(wt)); random: Gaussian, flat PSD over a "
                "band (excitation.random)"),
      numberKey("excitation.amplitude", scene.excitation.amplitude, "m",
                "amplitude a of a harmonic base or prescribed motion", 0.0, false),
      optionalNumberKey("excitation.force_amplitude", "N",
                        "amplitude F0 of a harmonic force on M (force mode)", 0.0, false),
      numberKey("excitation.frequency", scene.excitation.frequency, "Hz",
                "frequency f = w / 2 pi of a harmonic drive", 0.0, true),
      optionalNumberKey("excitation.random.acceleration_psd", "m^2 s^-4 / Hz",
                        "random base or prescribed drive: one-sided PSD of the acceleration "
                        "over the band",
                        0.0, false),
      optionalNumberKey("excitation.random.force_psd", "N^2 / Hz",
                        "random force drive: one-sided PSD of the force over the band", 0.0,
                        false),
      optionalNumberKey("excitation.random.f_low", "Hz", "the band's lower edge", 0.0, true),
      optionalNumberKey("excitation.random.f_high", "Hz", "the band's upper edge", 0.0, true),
      integerKey("excitation.random.seed", nullptr,
                 "the signal's realization (default 1); same seed, same signal", 0, 1.8e19),
      optionalNumberKey("excitation.random.segment", "s",
                        "Welch segment of the spectra (resolution 1 / segment; default: "
                        "time.window / 8)",
                        0.0, true),
  };
}

Schema buildSchema() {
  const Scene scene;
  const OutputSettings output;
  const RenderSettings& render = output.rendering;
  std::vector<KeySpec> s = {
      integerKey("schema_version", 1, "case file format version", 1, 1),

      numberKey("primary.mass", scene.primary.mass, "kg", "primary mass M (eq. 1)", 0.0, true),
      numberKey("primary.stiffness", scene.primary.stiffness, "N/m", "primary spring k", 0.0, true),
      numberKey("primary.damping", scene.primary.damping, "N s/m", "primary damper c", 0.0, false),
      structured("primary.modes", "-",
                 "the structure's modes instead: a list of {mass, stiffness, damping or "
                 "damping_ratio, shape, participation}, the first in place of primary.mass, "
                 "stiffness, damping (docs/structures.md)"),

      numberKey("cavity.length", scene.cavity.length, "m", "L, along x (excitation)", 0.0, true),
      numberKey("cavity.height", scene.cavity.height, "m", "H, along y (gravity along -y)", 0.0,
                true),
      numberKey("cavity.width", scene.cavity.width, "m", "W, along z", 0.0, true),
      KeySpec{"cavity.material", KeyType::Material, "acrylic", "",
              "wall material for eq. (7) (library name or object)"},

      integerKey("particles.count", nullptr,
                 "number of particles (default " + std::to_string(kDefaultCount) +
                     " when mass_ratio is absent)",
                 0, 100000),
      optionalNumberKey("particles.mass_ratio", "-",
                        "lambda = N m / M; the count is rounded to the nearest integer", 0.0,
                        false),
      numberKey("particles.radius", Species{}.radius, "m", "particle radius r", 0.0, true),
      KeySpec{"particles.material", KeyType::Material, "acrylic", "",
              "particle material (library name or object)"},
      integerKey("particles.seed", scene.seed, "initial placement; same seed, same run", 0, 1.8e19),

      withMax(numberKey("contact.friction", scene.contact.friction, "-",
                        "Coulomb coefficient mu (eq. 9)", 0.0, false),
              100.0, false),
      withMax(
          optionalNumberKey("contact.alpha", "-",
                            "Tsuji damping constant (eq. 8); default " +
                                formatValue(scene.contact.alpha) + " unless restitution is given",
                            0.0, false),
          10.0, false),
      withMax(optionalNumberKey("contact.restitution", "-",
                                "coefficient of restitution; sets alpha exactly", 0.0, true),
              1.0, false),
      optionalNumberKey("contact.stiffness_particle", "N/m^1.5",
                        "kN particle-particle; absent: eq. (6) from the materials", 0.0, true),
      optionalNumberKey("contact.stiffness_wall", "N/m^1.5",
                        "kN particle-wall; absent: eq. (7) from the materials", 0.0, true),
      withMax(numberKey("contact.stiffness_scale", scene.contact.stiffnessScale, "-",
                        "multiplies both kN (given or from the materials): softer contacts, a "
                        "larger auto step; it changes the physics, so no preset uses it",
                        0.0, true),
              1.0, false),
      choiceKey("contact.tangential", nameOf(kTangentialModels, scene.contact.tangential),
                choiceNames(kTangentialModels),
                "mindlin: history spring capped by Coulomb; sliding: eq. (9) regularized"),
      choiceKey("contact.slip_spring", nameOf(kSlipSprings, scene.contact.slipSpringLessDashpot),
                choiceNames(kSlipSprings),
                "Mindlin in slip: the spring holds the Coulomb force, or that less the dashpot's "
                "force (LAMMPS)"),
      choiceKey("contact.precision", nameOf(kForcePrecisions, scene.contact.precision),
                choiceNames(kForcePrecisions),
                "the contact law's arithmetic: double, or single with double positions and "
                "sums (a bench rung)"),
      KeySpec{"contact.rotation", KeyType::Boolean, scene.contact.rotation, "",
              "integrate the spins (eq. 11); false: friction acts on the centres only"},
      numberKey("contact.slip_velocity", scene.contact.slipVelocity, "m/s",
                "regularization speed of the sliding law", 0.0, true),

      numberKey("gravity", -scene.gravity.y(), "m/s^2", "gravitational acceleration, along -y", 0.0,
                false),

      positiveOrAutoKey("time.step", "s",
                        "integration step, or \"auto\" (contact time / steps_per_contact)"),
      numberKey("time.settle", scene.time.settle, "s",
                "settling under gravity before the excitation", 0.0, false),
      numberKey("time.duration", scene.time.duration, "s", "excited time", 0.0, true),
      optionalNumberKey("time.window", "s",
                        "measurement window at the end (default: half the duration), rounded "
                        "down to whole periods",
                        0.0, true),
      numberKey("time.impact_speed", 1.0, "m/s",
                "largest impact speed the step must resolve (auto step, step limit)", 0.0, true),
      // Fewer than 10 at time.impact_speed is allowed for the bench's ladder (the impacts a
      // run meets are slower, so longer); the run warns `steps_per_contact` when they are not.
      withMax(numberKey("time.steps_per_contact", 50.0, "-",
                        "steps per Hertz contact time for \"auto\"", 6.0, false),
              1.0e6, false),

      numberKey("neighbor.skin_ratio", scene.skinRatio, "-", "Verlet skin / largest radius", 0.0,
                true),
      integerKey(
          "neighbor.sort_interval", scene.sortInterval,
          "renumber beds of 512+ particles in cell order every this many rebuilds (0: never)", 0,
          1000000),
      KeySpec{"output.trajectory.enabled", KeyType::Boolean, output.trajectory, "",
              "record a trajectory (DIR/trajectory.json + .bin)"},
      numberKey("output.trajectory.frames_per_period", 24.0, "-", "frames per excitation period",
                0.0, true),
      optionalNumberKey("output.trajectory.interval", "s",
                        "time between frames; replaces frames_per_period", 0.0, true),
      numberKey("output.trajectory.periods", 2.0, "-",
                "recorded span: the last this many excitation periods", 0.0, true),
      intervalOrFalseKey("output.timeseries.interval",
                         "time between the rows of DIR/timeseries.csv (default: 1/48 of an "
                         "excitation period); false: no time series"),
      intervalOrFalseKey("output.checkpoint.interval",
                         "simulated time between checkpoints of the whole state, which "
                         "`run --resume` and a resumed study continue from (default: 1 s); "
                         "false: none"),
      KeySpec{"output.render.enabled", KeyType::Boolean, output.render, "",
              "render DIR/frames after the run (records the trajectory too)"},
      choiceKey("output.render.view", nameOf(kViews, render.view), choiceNames(kViews),
                "camera: three-quarter perspective, side (x-y) or top (x-z)"),
      integerKey("output.render.width", render.width, "image width in pixels", 16, 8192),
      integerKey("output.render.height", render.height, "image height in pixels", 16, 8192),
      choiceKey("output.render.colour", nameOf(kColours, render.colour), choiceNames(kColours),
                "speed relative to the cavity, floor contact, or one colour"),
      optionalNumberKey("output.render.speed_max", "m/s",
                        "top of the speed colour bar (default: 98th percentile)", 0.0, true),
      KeySpec{"output.render.contact_sheet", KeyType::Boolean, render.contactSheet, "",
              "also a grid of one period's phases (contact_sheet.png)"},
      KeySpec{"output.render.marks", KeyType::Boolean, render.marks, "",
              "draw a band on each sphere so rotation shows"},
      KeySpec{"output.render.vtk", KeyType::Boolean, render.vtk, "",
              "also VTK PolyData frames and a .pvd series for ParaView"},
      KeySpec{"output.render.video", KeyType::Boolean, render.video, "",
              "also flow.mp4 (H.264, 24 frames/s) and flow.webp (looping), through ffmpeg"},
      withMax(
          numberKey("limits.max_overlap_ratio", scene.limits.maxOverlapRatio, "-",
                    "stop the run when an overlap exceeds this fraction of a radius", 0.0, true),
          1.0, false),
  };
  for (KeySpec& k : excitationKeys(scene)) s.push_back(std::move(k));
  for (const std::string base : {"cavity.material", "particles.material"}) {
    for (KeySpec& k : materialKeys(base)) s.push_back(std::move(k));
  }
  pairAlternatives(s, "particles.count", "particles.mass_ratio", kDefaultCount);
  pairAlternatives(s, "contact.alpha", "contact.restitution", scene.contact.alpha);
  return Schema(std::move(s), {},
                "a key name cannot hold '.'; nest objects instead, e.g. "
                "{\"cavity\": {\"length\": ...}}");
}

}  // namespace

const Schema& caseSchema() {
  static const Schema schema = buildSchema();
  return schema;
}

const KeySpec* findKey(const std::string& path) { return caseSchema().find(path); }

}  // namespace granudamp

#include "case_schema.hpp"

#include <algorithm>

#include "output_settings.hpp"

namespace granudamp {

namespace {

KeySpec number(std::string path, double fallback, std::string unit, std::string doc,
               double min, bool exclusive) {
  KeySpec k{std::move(path), KeyType::Number, fallback, std::move(unit), std::move(doc)};
  k.min = min;
  k.minExclusive = exclusive;
  return k;
}

KeySpec optionalNumber(std::string path, std::string unit, std::string doc, double min,
                       bool exclusive) {
  KeySpec k = number(std::move(path), 0.0, std::move(unit), std::move(doc), min, exclusive);
  k.fallback = nullptr;
  return k;
}

KeySpec positiveOrAuto(std::string path, std::string unit, std::string doc) {
  KeySpec k{std::move(path), KeyType::NumberOrAuto, "auto", std::move(unit), std::move(doc)};
  k.min = 0.0;
  k.minExclusive = true;
  return k;
}

KeySpec bounded(KeySpec k, double max, bool exclusive) {
  k.max = max;
  k.maxExclusive = exclusive;
  return k;
}

KeySpec choice(std::string path, std::string fallback, std::vector<std::string> choices,
               std::string doc) {
  KeySpec k{std::move(path), KeyType::String, fallback, "", std::move(doc)};
  k.choices = std::move(choices);
  return k;
}

KeySpec integer(std::string path, nlohmann::json fallback, std::string doc, double min,
                double max) {
  KeySpec k{std::move(path), KeyType::Integer, std::move(fallback), "", std::move(doc)};
  k.min = min;
  k.max = max;
  return k;
}

std::vector<KeySpec> materialKeys(const std::string& base) {
  // Required members of a material object: no defaults.
  return {
      optionalNumber(base + ".density", "kg/m^3", "density", 0.0, true),
      optionalNumber(base + ".youngs_modulus", "Pa", "Young's modulus E", 0.0, true),
      bounded(optionalNumber(base + ".poisson_ratio", "-", "Poisson ratio nu", -1.0, true), 0.5,
              true),
  };
}

std::vector<KeySpec> buildSchema() {
  std::vector<KeySpec> s = {
      integer("schema_version", 1, "case file format version", 1, 1),

      number("primary.mass", 0.293, "kg", "primary mass M (eq. 1)", 0.0, true),
      number("primary.stiffness", 1602.7, "N/m", "primary spring k", 0.0, true),
      number("primary.damping", 0.116, "N s/m", "primary damper c", 0.0, false),

      choice("excitation.mode", "base", {"base", "prescribed"},
             "base: support u = a sin(wt) drives M (eq. 1); prescribed: the cavity follows "
             "X = a sin(wt)"),
      number("excitation.amplitude", 1.0e-3, "m", "amplitude a", 0.0, false),
      number("excitation.frequency", 11.2, "Hz", "frequency f = w / 2 pi", 0.0, true),

      number("cavity.length", 0.058, "m", "L, along x (excitation)", 0.0, true),
      number("cavity.height", 0.038, "m", "H, along y (gravity along -y)", 0.0, true),
      number("cavity.width", 0.038, "m", "W, along z", 0.0, true),
      KeySpec{"cavity.material", KeyType::Material, "acrylic", "",
              "wall material for eq. (7) (library name or object)"},

      integer("particles.count", nullptr,
              "number of particles (default 200 when mass_ratio is absent)", 0, 100000),
      optionalNumber("particles.mass_ratio", "-",
                     "lambda = N m / M; the count is rounded to the nearest integer", 0.0, false),
      number("particles.radius", 0.003, "m", "particle radius r", 0.0, true),
      KeySpec{"particles.material", KeyType::Material, "acrylic", "",
              "particle material (library name or object)"},
      integer("particles.seed", 1, "initial placement; same seed, same run", 0, 1.8e19),

      bounded(number("contact.friction", 0.52, "-", "Coulomb coefficient mu (eq. 9)", 0.0, false),
              100.0, false),
      bounded(optionalNumber("contact.alpha", "-",
                             "Tsuji damping constant (eq. 8); default 0.077 unless restitution "
                             "is given",
                             0.0, false),
              10.0, false),
      bounded(optionalNumber("contact.restitution", "-",
                             "coefficient of restitution; sets alpha exactly", 0.0, true),
              1.0, false),
      optionalNumber("contact.stiffness_particle", "N/m^1.5",
                     "kN particle-particle; absent: eq. (6) from the materials", 0.0, true),
      optionalNumber("contact.stiffness_wall", "N/m^1.5",
                     "kN particle-wall; absent: eq. (7) from the materials", 0.0, true),
      choice("contact.tangential", "mindlin", {"mindlin", "sliding"},
             "mindlin: history spring capped by Coulomb; sliding: eq. (9) regularized"),
      choice("contact.slip_spring", "coulomb", {"coulomb", "coulomb_less_dashpot"},
             "Mindlin in slip: the spring holds the Coulomb force, or that less the dashpot's "
             "force (LAMMPS)"),
      KeySpec{"contact.rotation", KeyType::Boolean, true, "",
              "integrate the spins (eq. 11); false: friction acts on the centres only"},
      number("contact.slip_velocity", 1.0e-3, "m/s",
             "regularization speed of the sliding law", 0.0, true),

      number("gravity", 9.81, "m/s^2", "gravitational acceleration, along -y", 0.0, false),

      positiveOrAuto("time.step", "s",
                     "integration step, or \"auto\" (contact time / steps_per_contact)"),
      number("time.settle", 0.5, "s", "settling under gravity before the excitation", 0.0,
             false),
      number("time.duration", 4.0, "s", "excited time", 0.0, true),
      optionalNumber("time.window", "s",
                     "measurement window at the end (default: half the duration), rounded "
                     "down to whole periods",
                     0.0, true),
      number("time.impact_speed", 1.0, "m/s",
             "largest impact speed the step must resolve (auto step, step limit)", 0.0, true),
      bounded(number("time.steps_per_contact", 50.0, "-",
                     "steps per Hertz contact time for \"auto\"", 10.0, false),
              1.0e6, false),

      number("neighbor.skin_ratio", 0.2, "-", "Verlet skin / largest radius", 0.0, true),
      integer("neighbor.sort_interval", 10,
              "renumber beds of 512+ particles in cell order every this many rebuilds (0: never)",
              0, 1000000),
      KeySpec{"output.trajectory.enabled", KeyType::Boolean, false, "",
              "record a trajectory (DIR/trajectory.json + .bin)"},
      number("output.trajectory.frames_per_period", 24.0, "-",
             "frames per excitation period", 0.0, true),
      optionalNumber("output.trajectory.interval", "s",
                     "time between frames; replaces frames_per_period", 0.0, true),
      number("output.trajectory.periods", 2.0, "-",
             "recorded span: the last this many excitation periods", 0.0, true),
      KeySpec{"output.render.enabled", KeyType::Boolean, false, "",
              "render DIR/frames after the run (records the trajectory too)"},
      choice("output.render.view", "perspective", choiceNames(kViewNames),
             "camera: three-quarter perspective, side (x-y) or top (x-z)"),
      integer("output.render.width", 1280, "image width in pixels", 16, 8192),
      integer("output.render.height", 720, "image height in pixels", 16, 8192),
      choice("output.render.colour", "speed", choiceNames(kColourNames),
             "speed relative to the cavity, floor contact, or one colour"),
      optionalNumber("output.render.speed_max", "m/s",
                     "top of the speed colour bar (default: 98th percentile)", 0.0, true),
      KeySpec{"output.render.contact_sheet", KeyType::Boolean, true, "",
              "also a grid of one period's phases (contact_sheet.png)"},
      KeySpec{"output.render.marks", KeyType::Boolean, true, "",
              "draw a band on each sphere so rotation shows"},
      KeySpec{"output.render.vtk", KeyType::Boolean, false, "",
              "also VTK PolyData frames and a .pvd series for ParaView"},
      bounded(number("limits.max_overlap_ratio", 0.2, "-",
                     "stop the run when an overlap exceeds this fraction of a radius", 0.0,
                     true),
              1.0, false),
  };
  for (const std::string base : {"cavity.material", "particles.material"}) {
    for (KeySpec& k : materialKeys(base)) s.push_back(std::move(k));
  }
  return s;
}

}  // namespace

const std::vector<KeySpec>& caseSchema() {
  static const std::vector<KeySpec> schema = buildSchema();
  return schema;
}

const KeySpec* findKey(const std::string& path) {
  for (const KeySpec& k : caseSchema()) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

bool isSection(const std::string& path) {
  const std::string prefix = path + ".";
  for (const KeySpec& k : caseSchema()) {
    if (k.path.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

std::vector<std::string> keysBelow(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> out;
  for (const KeySpec& k : caseSchema()) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), first) == out.end()) out.push_back(first);
  }
  return out;
}

}  // namespace granudamp

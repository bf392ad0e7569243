#include "case_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "case_schema.hpp"
#include "contact_law.hpp"
#include "material_library.hpp"
#include "placement.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& key, const std::string& section) {
  std::string best;
  std::size_t bestDistance = 1000;
  for (const std::string& candidate : keysBelow(section)) {
    const std::size_t d = editDistance(key, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  if (best.empty() || bestDistance > std::max<std::size_t>(3, key.size() / 2)) {
    std::string all;
    for (const std::string& k : keysBelow(section)) all += (all.empty() ? "" : ", ") + k;
    return "known keys here: " + all;
  }
  return "did you mean '" + (section.empty() ? best : section + "." + best) + "'?";
}

std::string rangeRule(const KeySpec& k) {
  std::string rule;
  if (k.min) rule += std::string(k.minExclusive ? "> " : ">= ") + formatValue(*k.min);
  if (k.max) {
    rule += std::string(rule.empty() ? "" : " and ") + (k.maxExclusive ? "< " : "<= ") +
            formatValue(*k.max);
  }
  return rule;
}

class Validator {
 public:
  explicit Validator(std::string source) : source_(std::move(source)) {}

  void fail(const std::string& dotted, const std::string& message) {
    problems_.push_back(source_ + ": " + jsonPointer(dotted) + ": " + message);
  }

  void checkObject(const json& object, const std::string& section) {
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string path = section.empty() ? it.key() : section + "." + it.key();
      if (it.key().find('.') != std::string::npos) {
        problems_.push_back(source_ + ": " + (section.empty() ? "" : jsonPointer(section)) + "/" +
                            it.key() + ": a key name cannot hold '.'; nest objects instead, "
                            "e.g. {\"cavity\": {\"length\": ...}}");
        continue;
      }
      const KeySpec* spec = findKey(path);
      if (spec) {
        checkValue(*spec, it.value());
      } else if (isSection(path)) {
        if (it.value().is_object()) {
          checkObject(it.value(), path);
        } else {
          fail(path, "must be an object, got " + shownValue(it.value()));
        }
      } else {
        fail(path, "unknown key; " + suggestion(it.key(), section));
      }
    }
  }

  void checkValue(const KeySpec& k, const json& v) {
    switch (k.type) {
      case KeyType::NumberOrAuto:
        if (v.is_string() && v.get<std::string>() == "auto") return;
        if (!v.is_number()) {
          fail(k.path, "must be a number (" + k.unit + ") or \"auto\", got " + shownValue(v));
          return;
        }
        checkNumber(k, v);
        return;
      case KeyType::Number:
        if (!v.is_number()) {
          fail(k.path, "must be a number" + unitNote(k) + ", got " + shownValue(v));
          return;
        }
        checkNumber(k, v);
        return;
      case KeyType::Integer:
        if (!v.is_number_integer() &&
            !(v.is_number_float() && std::isfinite(v.get<double>()) &&
              std::floor(v.get<double>()) == v.get<double>())) {
          fail(k.path, "must be an integer, got " + shownValue(v));
          return;
        }
        checkNumber(k, v);
        return;
      case KeyType::String:
        if (!v.is_string() ||
            std::find(k.choices.begin(), k.choices.end(), v.get<std::string>()) ==
                k.choices.end()) {
          std::string list;
          for (const std::string& c : k.choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
          fail(k.path, "must be one of " + list + ", got " + shownValue(v));
        }
        return;
      case KeyType::Boolean:
        if (!v.is_boolean()) fail(k.path, "must be true or false, got " + shownValue(v));
        return;
      case KeyType::Material:
        if (v.is_string()) {
          if (!findMaterial(v.get<std::string>())) {
            std::string list;
            for (const NamedMaterial& m : materialLibrary()) {
              list += (list.empty() ? "\"" : ", \"") + m.name + "\"";
            }
            fail(k.path, "unknown material; the library has " + list +
                             ", or give an object {density, youngs_modulus, poisson_ratio}, "
                             "got " + shownValue(v));
          }
        } else if (v.is_object()) {
          checkObject(v, k.path);
          for (const char* member : {"density", "youngs_modulus", "poisson_ratio"}) {
            if (!v.contains(member)) fail(k.path + "." + member, "missing (required in a material)");
          }
        } else {
          fail(k.path, "must be a material name or an object, got " + shownValue(v));
        }
        return;
    }
  }

  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }
  const std::string& source() const { return source_; }

 private:
  static std::string unitNote(const KeySpec& k) {
    return k.unit.empty() || k.unit == "-" ? "" : " (" + k.unit + ")";
  }

  void checkNumber(const KeySpec& k, const json& v) {
    const double x = v.get<double>();
    if (!std::isfinite(x)) {
      fail(k.path, "must be finite, got " + shownValue(v));
      return;
    }
    const bool low = k.min && (k.minExclusive ? x <= *k.min : x < *k.min);
    const bool high = k.max && (k.maxExclusive ? x >= *k.max : x > *k.max);
    if (low || high) fail(k.path, "must be " + rangeRule(k) + ", got " + shownValue(v));
  }

  std::string source_;
  std::vector<std::string> problems_;
};

}  // namespace

json* locateKey(json& document, const std::string& dotted, bool create) {
  json* node = &document;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string key = dotted.substr(start, dot == std::string::npos ? dotted.npos : dot - start);
    if (!node->is_object()) {
      if (!create) return nullptr;
      *node = json::object();
    }
    if (!node->contains(key)) {
      if (!create) return nullptr;
    }
    node = &(*node)[key];
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

namespace {

const json* find(const json& document, const std::string& dotted) {
  return locateKey(const_cast<json&>(document), dotted, false);
}

Material materialFrom(const json& v) {
  if (v.is_string()) return *findMaterial(v.get<std::string>());
  return Material{v.at("density").get<double>(), v.at("youngs_modulus").get<double>(),
                  v.at("poisson_ratio").get<double>()};
}

}  // namespace

CaseError::CaseError(std::vector<std::string> problems)
    : std::runtime_error(joinLines(problems)), problems_(std::move(problems)) {}

json readJsonFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw CaseError({path + ": not a regular file"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError({path + ": cannot open the file for reading"});
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Line and column of the byte where parsing stopped.
    std::size_t line = 1, column = 1;
    const std::size_t stop = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < stop; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("column"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw CaseError({path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": JSON syntax error: " + reason});
  } catch (const json::out_of_range& e) {  // e.g. 1e999: not a finite double
    std::string reason = e.what();
    reason = reason.substr(reason.find(']') + 2);
    throw CaseError({path + ": JSON number out of range: " + reason});
  }
}

const char* alternativeKey(const std::string& path) {
  static const std::pair<const char*, const char*> pairs[] = {
      {"particles.count", "particles.mass_ratio"}, {"contact.alpha", "contact.restitution"}};
  for (const auto& [a, b] : pairs) {
    if (path == a) return b;
    if (path == b) return a;
  }
  return nullptr;
}

namespace {

void eraseKey(json& document, const std::string& path) {
  const std::size_t dot = path.rfind('.');
  json* parent =
      dot == std::string::npos ? &document : locateKey(document, path.substr(0, dot), false);
  if (parent && parent->is_object()) {
    parent->erase(dot == std::string::npos ? path : path.substr(dot + 1));
  }
}

}  // namespace

void setCaseValue(json& document, const std::string& path, const json& value,
                  const std::string& where) {
  if (!findKey(path)) {
    const std::size_t dot = path.rfind('.');
    const std::string section = dot == std::string::npos ? "" : path.substr(0, dot);
    const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
    const std::string hint = isSection(path) ? "is a section; set one of its keys"
                                             : "unknown key; " + suggestion(key, section);
    throw CaseError({where + "'" + path + "' " + hint});
  }
  // A material sub-key on a named (or default) material starts from the library entry.
  for (const std::string base : {"cavity.material", "particles.material"}) {
    if (path.rfind(base + ".", 0) != 0) continue;
    json* current = locateKey(document, base, false);
    const json name = current ? *current : findKey(base)->fallback;
    if (!name.is_string()) continue;
    if (const auto m = findMaterial(name.get<std::string>())) {
      *locateKey(document, base, true) = json{{"density", m->density},
                                           {"youngs_modulus", m->youngsModulus},
                                           {"poisson_ratio", m->poissonRatio}};
    }
  }
  // Setting one of a pair of alternatives replaces the other.
  if (const char* other = alternativeKey(path)) eraseKey(document, other);
  if (value.is_null()) {  // null: back to the default
    eraseKey(document, path);
    return;
  }
  *locateKey(document, path, true) = value;
}

std::pair<std::string, json> parseAssignment(const std::string& assignment,
                                             const std::string& where) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw CaseError({where + "expected PATH=VALUE"});
  // Case files pass the JSON parser's UTF-8 check; --set arrives from the shell as raw bytes,
  // and a bare word is kept as it is: check it here, or writing the case out would fail.
  try {
    (void)json(assignment).dump();
  } catch (const json::type_error&) {
    throw CaseError({where + "not valid UTF-8"});
  }
  const std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error&) {
    value = text;  // a bare word such as lead or auto
  } catch (const json::out_of_range&) {
    throw CaseError({where + "the value is not a finite number"});
  }
  return {assignment.substr(0, eq), value};
}

void applyOverride(json& document, const std::string& assignment, const std::string& source) {
  const std::string where = source + ": --set " + assignment + ": ";
  const auto [path, value] = parseAssignment(assignment, where);
  setCaseValue(document, path, value, where);
}

LoadedCase resolveCase(const json& document, const std::string& source) {
  Validator v(source);
  if (!document.is_object()) {
    v.fail("", "a case must be a JSON object, got " + shownValue(document));
    throw CaseError(v.problems());
  }
  v.checkObject(document, "");
  const auto given = [&](const char* path) { return find(document, path) != nullptr; };
  if (given("particles.count") && given("particles.mass_ratio")) {
    v.fail("particles", "give either count or mass_ratio, not both");
  }
  if (given("contact.alpha") && given("contact.restitution")) {
    v.fail("contact", "give either alpha or restitution, not both");
  }
  if (!v.ok()) throw CaseError(v.problems());

  // Defaults: every key of the schema with a fallback (material sub-keys come with objects).
  json resolved = document;
  for (const KeySpec& k : caseSchema()) {
    if (k.fallback.is_null() || k.path.find(".material.") != std::string::npos) continue;
    if (!find(resolved, k.path)) *locateKey(resolved, k.path, true) = k.fallback;
  }
  const auto get = [&](const std::string& path) { return *find(resolved, path); };
  const auto number = [&](const std::string& path) { return get(path).get<double>(); };
  const auto has = [&](const std::string& path) { return find(resolved, path) != nullptr; };

  if (!has("particles.count") && !has("particles.mass_ratio")) {
    *locateKey(resolved, "particles.count", true) = 200;
  }
  if (!has("contact.alpha") && !has("contact.restitution")) {
    *locateKey(resolved, "contact.alpha", true) = 0.077;
  }
  if (!has("time.window")) *locateKey(resolved, "time.window", true) = number("time.duration") / 2.0;

  LoadedCase out;
  out.source = source;
  Scene& s = out.scene;
  DerivedValues& d = out.derived;
  s.primary = PrimarySystem{number("primary.mass"), number("primary.stiffness"),
                            number("primary.damping")};
  s.excitation = Excitation{get("excitation.mode") == "base" ? ExcitationMode::Base
                                                             : ExcitationMode::Prescribed,
                            number("excitation.amplitude"), number("excitation.frequency")};
  s.cavity = CavityGeometry{number("cavity.length"), number("cavity.height"),
                            number("cavity.width"), materialFrom(get("cavity.material"))};
  Species species;
  species.radius = number("particles.radius");
  species.material = materialFrom(get("particles.material"));
  d.particleMass = sphereMass(species);
  if (has("particles.mass_ratio")) {
    const double count = std::round(number("particles.mass_ratio") * s.primary.mass / d.particleMass);
    if (count > 100000) {
      v.fail("particles.mass_ratio", "gives " + formatValue(count) +
                                         " particles, above the limit of 100000");
      throw CaseError(v.problems());
    }
    species.count = static_cast<int>(count);
  } else {
    species.count = get("particles.count").get<int>();
  }
  d.particleCount = species.count;
  d.massRatio = species.count * d.particleMass / s.primary.mass;
  s.species = {species};
  s.seed = get("particles.seed").get<std::uint64_t>();

  s.contact.friction = number("contact.friction");
  if (has("contact.restitution")) {
    d.restitution = number("contact.restitution");
    s.contact.alpha = alphaFromRestitution(d.restitution);
    const double maxAlpha = findKey("contact.alpha")->max.value();
    if (s.contact.alpha > maxAlpha) {
      v.fail("contact.restitution",
             "implies alpha = " + formatValue(s.contact.alpha) + ", above the limit " +
                 formatValue(maxAlpha) + " (restitution must be >= " +
                 formatValue(restitutionFromAlpha(maxAlpha)) + "), got " +
                 formatValue(d.restitution));
    }
  } else {
    s.contact.alpha = number("contact.alpha");
    d.restitution = restitutionFromAlpha(s.contact.alpha);
  }
  d.alpha = s.contact.alpha;
  if (has("contact.stiffness_particle")) s.contact.stiffnessParticle = number("contact.stiffness_particle");
  if (has("contact.stiffness_wall")) s.contact.stiffnessWall = number("contact.stiffness_wall");
  s.contact.tangential =
      get("contact.tangential") == "mindlin" ? TangentialModel::Mindlin : TangentialModel::Sliding;
  s.contact.slipVelocity = number("contact.slip_velocity");
  s.contact.rotation = get("contact.rotation").get<bool>();
  s.contact.slipSpringLessDashpot = get("contact.slip_spring") == "coulomb_less_dashpot";
  s.gravity = Vec3(0.0, -number("gravity"), 0.0);
  s.skinRatio = number("neighbor.skin_ratio");
  s.sortInterval = get("neighbor.sort_interval").get<int>();
  s.limits.maxOverlapRatio = number("limits.max_overlap_ratio");
  s.settingNames = SettingNames{"time.step", "limits.max_overlap_ratio", "the contact keys"};
  s.time.settle = number("time.settle");
  s.time.duration = number("time.duration");
  s.time.window = number("time.window");

  const double period = 1.0 / s.excitation.frequency;
  // Cross-field checks, all reported together.
  const double diameter = 2.0 * species.radius;
  if (diameter >= std::min({s.cavity.length, s.cavity.height, s.cavity.width})) {
    v.fail("particles.radius", "a particle of diameter " + formatValue(diameter) +
                                   " m does not fit in the " + formatValue(s.cavity.length) +
                                   " x " + formatValue(s.cavity.height) + " x " +
                                   formatValue(s.cavity.width) + " m cavity");
  } else {
    d.placementCapacity = placementCapacity(s.cavity, species.radius);
    if (species.count > d.placementCapacity) {
      v.fail(has("particles.mass_ratio") ? "particles.mass_ratio" : "particles.count",
             formatValue(species.count) + " particles of radius " + formatValue(species.radius) +
                 " m do not fit: the placement lattice holds " +
                 std::to_string(d.placementCapacity));
    }
  }
  if (s.time.window > s.time.duration) {
    v.fail("time.window", "must not exceed time.duration (" + formatValue(s.time.duration) +
                              " s), got " + formatValue(s.time.window));
  } else if (s.time.window * s.excitation.frequency < 1.0 - 1e-9) {
    if (find(document, "time.window")) {
      v.fail("time.window", "must hold at least one excitation period (" + formatValue(period) +
                                " s), got " + formatValue(s.time.window));
    } else {
      v.fail("time.duration", "half of it (the default time.window) must hold at least one "
                              "excitation period (" + formatValue(period) + " s), got " +
                                  formatValue(s.time.duration));
    }
  }

  // Time step against the shortest Hertz contact time at the largest impact speed.
  const double impactSpeed = number("time.impact_speed");
  const PairCoefficients pair = makePairCoefficients(
      species.radius, d.particleMass, species.material, species.radius, d.particleMass,
      species.material, s.contact, s.contact.stiffnessParticle);
  const PairCoefficients wall =
      makePairCoefficients(species.radius, d.particleMass, species.material, kInfinite,
                           kInfinite, s.cavity.material, s.contact, s.contact.stiffnessWall);
  d.stiffnessParticle = pair.kn;
  d.stiffnessWall = wall.kn;
  d.contactTime = std::min(hertzContactTime(pair.kn, pair.effMass, impactSpeed),
                           hertzContactTime(wall.kn, wall.effMass, impactSpeed));
  d.stepLimit = d.contactTime / 10.0;
  if (get("time.step").is_string()) {
    d.timeStep = d.contactTime / number("time.steps_per_contact");
  } else {
    d.timeStep = number("time.step");
    if (d.timeStep > d.stepLimit && species.count > 0) {
      v.fail("time.step", "must be at most " + formatValue(d.stepLimit) +
                              " s (10 steps per Hertz contact time, " +
                              formatValue(d.contactTime) + " s at time.impact_speed " +
                              formatValue(impactSpeed) + " m/s); " +
                              formatValue(d.contactTime / 50.0) +
                              " s (50 steps) is accurate, or use \"auto\"; got " +
                              formatValue(d.timeStep));
    }
  }
  if (d.timeStep > period / 20.0) {
    v.fail("time.step", "must be at most 1/20 of the excitation period (" +
                            formatValue(period / 20.0) + " s), got " + formatValue(d.timeStep));
  }
  const double steps = (s.time.settle + s.time.duration) / d.timeStep;
  if (steps > 1e11) {
    v.fail("time.step", "makes " + formatValue(steps) + " steps over time.settle + "
                        "time.duration, above the limit of 1e11, got " + formatValue(d.timeStep));
  }
  s.time.step = d.timeStep;

  OutputSettings& o = out.output;
  o.render = get("output.render.enabled").get<bool>();
  o.trajectory = o.render || get("output.trajectory.enabled").get<bool>();
  o.frameInterval = has("output.trajectory.interval")
                        ? number("output.trajectory.interval")
                        : period / number("output.trajectory.frames_per_period");
  o.span = std::min(number("output.trajectory.periods") * period, s.time.duration);
  if (o.trajectory && o.frameInterval > o.span) {
    v.fail(has("output.trajectory.interval") ? "output.trajectory.interval"
                                             : "output.trajectory.frames_per_period",
           "frames are " + formatValue(o.frameInterval) + " s apart, longer than the recorded span (" +
               formatValue(o.span) + " s, output.trajectory.periods or time.duration)");
  }
  if (o.trajectory && o.frameInterval < d.timeStep) {
    v.fail(has("output.trajectory.interval") ? "output.trajectory.interval"
                                             : "output.trajectory.frames_per_period",
           "frames would be closer than one time step (" + formatValue(d.timeStep) + " s)");
  }
  RenderSettings& rs = o.rendering;
  const std::string view = get("output.render.view").get<std::string>();
  rs.view = view == "side" ? ViewChoice::Side : view == "top" ? ViewChoice::Top : ViewChoice::Perspective;
  rs.width = get("output.render.width").get<int>();
  rs.height = get("output.render.height").get<int>();
  const std::string colour = get("output.render.colour").get<std::string>();
  rs.colour = colour == "contact" ? ColourChoice::Contact
              : colour == "single" ? ColourChoice::Single : ColourChoice::Speed;
  rs.speedMax = has("output.render.speed_max") ? number("output.render.speed_max") : 0.0;
  rs.contactSheet = get("output.render.contact_sheet").get<bool>();
  rs.vtk = get("output.render.vtk").get<bool>();
  rs.marks = get("output.render.marks").get<bool>();
  if (!v.ok()) throw CaseError(v.problems());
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

std::string jsonPointer(const std::string& dotted) {
  std::string p = "/" + dotted;
  std::replace(p.begin(), p.end(), '.', '/');
  return p;
}

std::string shownValue(const json& value) {
  std::string s = value.dump(-1, ' ', false, json::error_handler_t::replace);
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

std::string formatValue(double v, int digits) {
  std::ostringstream out;
  out.precision(digits);
  out << v;
  return out.str();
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

#include "design_schema.hpp"

#include <limits>

namespace granudamp {

namespace {

// Counts are read as int.
constexpr double kMaxInt = std::numeric_limits<int>::max();

Schema buildDesignSchema() {
  std::vector<KeySpec> keys = {
      withRule(integerKey("schema_version", 1, "design file format version", 1, 1), "must be 1"),
      choiceKey("kind", nullptr, {"design"}, "what makes the file a design (required)"),
      withRule(KeySpec{"title", KeyType::String, nullptr, "",
                       "shown on the design page (default: the file's name)"},
               "must be a string"),
      structured("base", "", "the base case, as in a study"),
      structured("set", "", "case keys by dotted path, as in a study"),
      structured("frequency", "Hz", "the band: {from, to, step or count, tolerance}"),
      structured("fidelity", "", "the preset, as in a study"),
      structured("steady_state", "", "the criterion's keys, as in a study"),
      structured("continuation", "", "as in a study"),
      withRule(choiceKey("objective", "peak", {"peak", "band_rms"},
                         "what a design minimizes over the band"),
               "must be \"peak\" (the peak r.m.s. over the band) or \"band_rms\" (the r.m.s. "
               "over the band)"),
      structured("variables", "", "{case key: {from, to} or {levels: [...]}}: what varies"),
      withRule(optionalNumberKey("constraints.max_mass_ratio", "-",
                                 "no design's particles.mass_ratio above it", 0.0, true),
               "must be a number > 0"),
      literalInteger("budget.points", "simulated points over the whole search", 1, kMaxInt,
                     "must be an integer >= 1 (simulated points over the whole search)"),
      withRule(optionalNumberKey("budget.core_seconds", "s",
                                 "the runs' wall times summed over the whole search", 0.0, true),
               "must be a number > 0 (the runs' wall times summed)"),
      literalInteger("search.initial_designs",
                     "space-filling designs before the surrogate leads (default 5)", 2, kMaxInt,
                     "must be an integer >= 2"),
      withRule(optionalNumberKey("search.stop_fraction", "-",
                                 "stop when the expected improvement is below this fraction of "
                                 "the best design's standard error (default 0.1)",
                                 0.0, true),
               "must be a number > 0"),
  };
  std::vector<SchemaSection> sections = {
      {"constraints", "the constraint is max_mass_ratio", "must be {max_mass_ratio}"},
      {"budget", "the budget is points and/or core_seconds", "must be {points, core_seconds}"},
      {"search", "search has initial_designs and stop_fraction",
       "must be {initial_designs, stop_fraction}"},
  };
  return Schema(std::move(keys), std::move(sections), "");
}

Schema buildVariableSchema() {
  std::vector<KeySpec> keys;
  // The case schema's order: a tie of did-you-mean goes to the first (lenght: length).
  for (const char* key : {"cavity.length", "cavity.height", "cavity.width", "particles.count",
                          "particles.mass_ratio", "particles.radius", "particles.material"}) {
    keys.push_back(structured(key, "", "{from, to} or {levels: [...]} (a material: names)"));
  }
  // Named in full wherever no variable is near: a variable is a case key, dotted.
  std::string all;
  for (const KeySpec& k : keys) all += (all.empty() ? "one of " : ", ") + k.path;
  std::vector<SchemaSection> sections;
  for (const char* section : {"", "cavity", "particles"}) {
    sections.push_back({section, all, "must be an object"});
  }
  return Schema(std::move(keys), std::move(sections), "");
}

}  // namespace

const Schema& designSchema() {
  static const Schema schema = buildDesignSchema();
  return schema;
}

const Schema& designVariableSchema() {
  static const Schema schema = buildVariableSchema();
  return schema;
}

std::string unknownVariableHint(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
  if (section.empty() || !designVariableSchema().isSection(section)) {
    return designVariableSchema().knownKeys("");
  }
  return designVariableSchema().unknownKeyHint(key.substr(dot + 1), section);
}

const Schema& designRangeSchema() {
  static const Schema schema(
      {structured("from", "", "lowest value"), structured("to", "", "highest value"),
       structured("levels", "", "the values (names for a material), instead of a range")},
      {{"", "a variable has from and to, or levels", "must be {from, to} or {levels: [...]}"}},
      "");
  return schema;
}

}  // namespace granudamp

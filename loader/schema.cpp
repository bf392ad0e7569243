#include "schema.hpp"

#include <algorithm>

namespace granudamp {

KeySpec numberKey(std::string path, nlohmann::json fallback, std::string unit, std::string doc,
                  double min, bool exclusive) {
  KeySpec k{std::move(path), KeyType::Number, std::move(fallback), std::move(unit), std::move(doc)};
  k.min = min;
  k.minExclusive = exclusive;
  return k;
}

KeySpec optionalNumberKey(std::string path, std::string unit, std::string doc, double min,
                          bool exclusive) {
  return numberKey(std::move(path), nullptr, std::move(unit), std::move(doc), min, exclusive);
}

KeySpec positiveOrAutoKey(std::string path, std::string unit, std::string doc) {
  KeySpec k{std::move(path), KeyType::NumberOrAuto, "auto", std::move(unit), std::move(doc)};
  k.min = 0.0;
  k.minExclusive = true;
  return k;
}

KeySpec integerKey(std::string path, nlohmann::json fallback, std::string doc, double min,
                   double max) {
  KeySpec k{std::move(path), KeyType::Integer, std::move(fallback), "", std::move(doc)};
  k.min = min;
  k.max = max;
  return k;
}

KeySpec choiceKey(std::string path, nlohmann::json fallback, std::vector<std::string> choices,
                  std::string doc) {
  KeySpec k{std::move(path), KeyType::String, std::move(fallback), "", std::move(doc)};
  k.choices = std::move(choices);
  return k;
}

KeySpec literalInteger(std::string path, std::string doc, double min, double max,
                       std::string rule) {
  KeySpec k = integerKey(std::move(path), nullptr, std::move(doc), min, max);
  k.integerLiteral = true;
  return withRule(std::move(k), std::move(rule));
}

KeySpec structured(std::string path, std::string unit, std::string doc) {
  return KeySpec{std::move(path), KeyType::Structured, nullptr, std::move(unit), std::move(doc)};
}

KeySpec withMax(KeySpec k, double max, bool exclusive) {
  k.max = max;
  k.maxExclusive = exclusive;
  return k;
}

KeySpec withRule(KeySpec k, std::string rule) {
  k.rule = std::move(rule);
  return k;
}

namespace {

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

}  // namespace

Schema::Schema(std::vector<KeySpec> keys, std::vector<SchemaSection> sections,
               std::string dottedKeyRule)
    : keys_(std::move(keys)),
      sections_(std::move(sections)),
      dottedKeyRule_(std::move(dottedKeyRule)) {}

const KeySpec* Schema::find(const std::string& path) const {
  for (const KeySpec& k : keys_) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

bool Schema::isSection(const std::string& path) const {
  const std::string prefix = path + ".";
  for (const KeySpec& k : keys_) {
    if (k.path.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

std::vector<std::string> Schema::keysBelow(const std::string& section) const {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> out;
  for (const KeySpec& k : keys_) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    const std::string first = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), first) == out.end()) out.push_back(first);
  }
  return out;
}

std::string Schema::unknownKeyHint(const std::string& key, const std::string& section) const {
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
    return knownKeys(section);
  }
  return "did you mean '" + (section.empty() ? best : section + "." + best) + "'?";
}

std::string Schema::knownKeys(const std::string& section) const {
  if (const SchemaSection* s = this->section(section)) return s->knownKeys;
  std::string all;
  for (const std::string& k : keysBelow(section)) all += (all.empty() ? "" : ", ") + k;
  return "known keys here: " + all;
}

std::string Schema::objectRule(const std::string& path) const {
  const SchemaSection* s = section(path);
  return s ? s->objectRule : "must be an object";
}

const SchemaSection* Schema::section(const std::string& path) const {
  for (const SchemaSection& s : sections_) {
    if (s.path == path) return &s;
  }
  return nullptr;
}

}  // namespace granudamp

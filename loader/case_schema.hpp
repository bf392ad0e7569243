#pragma once
// Every case key: its type, unit, default and allowed range. The single source for
// validation, defaults and the reference in docs/case_reference.md (a test keeps them in step).
// The defaults of numbers the engine also has are read from a default-made Scene (and
// RenderSettings), so that each default is written once, where the engine declares it.
#include <optional>
#include <string>
#include <vector>

#include "output_settings.hpp"
#include "scene.hpp"
#include "schema.hpp"

namespace granudamp {

const Schema& caseSchema();
const KeySpec* findKey(const std::string& path);  // in the case schema

// The names a case file uses for an engine choice: one table gives the schema's choices and
// default and the loader's reading of the name.
template <class T>
struct NamedChoice {
  const char* name;
  T value;
};

inline constexpr NamedChoice<ExcitationMode> kExcitationModes[] = {
    {"base", ExcitationMode::Base},
    {"prescribed", ExcitationMode::Prescribed},
    {"force", ExcitationMode::Force},
    {"free", ExcitationMode::Free}};
inline constexpr NamedChoice<DriveDirection> kDriveDirections[] = {
    {"horizontal", DriveDirection::Horizontal}, {"vertical", DriveDirection::Vertical}};
inline constexpr NamedChoice<SignalKind> kSignalKinds[] = {{"harmonic", SignalKind::Harmonic},
                                                           {"random", SignalKind::Random}};
inline constexpr NamedChoice<TangentialModel> kTangentialModels[] = {
    {"mindlin", TangentialModel::Mindlin}, {"sliding", TangentialModel::Sliding}};
// ContactSettings::slipSpringLessDashpot.
inline constexpr NamedChoice<bool> kSlipSprings[] = {{"coulomb", false},
                                                     {"coulomb_less_dashpot", true}};
inline constexpr NamedChoice<ForcePrecision> kForcePrecisions[] = {
    {"double", ForcePrecision::Double}, {"single", ForcePrecision::Single}};
inline constexpr NamedChoice<ViewChoice> kViews[] = {
    {"perspective", ViewChoice::Perspective}, {"side", ViewChoice::Side}, {"top", ViewChoice::Top}};
inline constexpr NamedChoice<ColourChoice> kColours[] = {{"speed", ColourChoice::Speed},
                                                         {"contact", ColourChoice::Contact},
                                                         {"single", ColourChoice::Single}};

template <class T, std::size_t N>
std::vector<std::string> choiceNames(const NamedChoice<T> (&table)[N]) {
  std::vector<std::string> names;
  for (const NamedChoice<T>& c : table) names.emplace_back(c.name);
  return names;
}

// The name of `value` (the table holds every value a case can choose).
template <class T, std::size_t N>
std::string nameOf(const NamedChoice<T> (&table)[N], T value) {
  for (const NamedChoice<T>& c : table) {
    if (c.value == value) return c.name;
  }
  return table[0].name;
}

// The value named `name`, if the table has it.
template <class T, std::size_t N>
std::optional<T> findNamed(const NamedChoice<T> (&table)[N], const std::string& name) {
  for (const NamedChoice<T>& c : table) {
    if (name == c.name) return c.value;
  }
  return std::nullopt;
}

// The value named `name`; the first entry's for a name the schema would have refused.
template <class T, std::size_t N>
T valueNamed(const NamedChoice<T> (&table)[N], const std::string& name) {
  return findNamed(table, name).value_or(table[0].value);
}

}  // namespace granudamp

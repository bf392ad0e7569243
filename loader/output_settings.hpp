#pragma once
// What a run writes besides result.json: a trajectory, and frames rendered from it.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace granudamp {

enum class ViewChoice { Perspective, Side, Top };
enum class ColourChoice { Speed, Contact, Single };

// The names of the choices, the one table that the case schema and the CLI both read; the
// first entry is the default.
template <typename Choice>
using ChoiceNames = std::array<std::pair<Choice, std::string_view>, 3>;
inline constexpr ChoiceNames<ViewChoice> kViewNames{
    {{ViewChoice::Perspective, "perspective"}, {ViewChoice::Side, "side"}, {ViewChoice::Top, "top"}}};
inline constexpr ChoiceNames<ColourChoice> kColourNames{
    {{ColourChoice::Speed, "speed"}, {ColourChoice::Contact, "contact"}, {ColourChoice::Single, "single"}}};

template <typename Choice>
std::vector<std::string> choiceNames(const ChoiceNames<Choice>& table) {
  std::vector<std::string> names;
  for (const auto& [choice, name] : table) names.emplace_back(name);
  return names;
}

// The choice called `name`; the names are checked against the table before (schema, CLI).
template <typename Choice>
Choice choiceNamed(const ChoiceNames<Choice>& table, std::string_view name) {
  for (const auto& [choice, known] : table) {
    if (known == name) return choice;
  }
  throw std::invalid_argument("unknown choice '" + std::string(name) + "'");
}

struct RenderSettings {
  ViewChoice view = ViewChoice::Perspective;
  int width = 1280, height = 720;  // pixels
  ColourChoice colour = ColourChoice::Speed;
  double speedMax = 0.0;           // m/s, top of the colour bar; 0: the 98th percentile
  bool contactSheet = true;
  bool marks = true;               // a band on each sphere shows its rotation
  bool vtk = false;                // also write VTK PolyData (.vtp per frame + .pvd) for ParaView
};

struct OutputSettings {
  bool trajectory = false;
  double frameInterval = 0.0;  // s
  double span = 0.0;           // s, the last part of the excited time that is recorded
  bool render = false;         // render DIR/frames after the run
  RenderSettings rendering;
};

}  // namespace granudamp

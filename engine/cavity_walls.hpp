#pragma once
// The six walls of the cavity, in the engine's wall order (bit w of a wall mask is wall w):
// the one table of their names.

namespace granudamp {

struct CavityWall {
  const char* name;   // in a diagnosis: "contact 12-floor (y = 0)"
  const char* plane;  // in result.json's walls_touched
};

inline constexpr CavityWall kCavityWalls[6] = {
    {"left wall (x = 0)", "x=0"},      {"right wall (x = L)", "x=L"},
    {"floor (y = 0)", "y=0 (floor)"},  {"ceiling (y = H)", "y=H (ceiling)"},
    {"back wall (z = 0)", "z=0"},      {"front wall (z = W)", "z=W"},
};

}  // namespace granudamp

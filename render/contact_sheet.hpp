#pragma once
// A contact sheet of one period, composed as the paper's Figure 6: eight instants of the last
// recorded period in time order, each tile cut to the cavity and labelled with its time, phase
// and the cavity's displacement (a gauge beside it), one colour bar and one caption for all.
#include <cstddef>
#include <vector>

#include "cavity_trace.hpp"
#include "frame_renderer.hpp"
#include "output_settings.hpp"
#include "trajectory_file.hpp"

namespace granudamp {

// Eight successive instants of the last recorded period, 1/8 of a period apart and ending at
// the last frame, as the indices of the frames nearest them, in time order, each once (a
// recording shorter than the period, or with fewer frames in it, gives fewer).
std::vector<std::size_t> contactSheetFrames(const Trajectory& t);

struct ContactSheetTile {
  std::size_t frame = 0;
  PixelRect scene;  // the cavity, filling it wherever it has moved
  // The displacement's gauge: a horizontal drive's under the tile, -amplitude at x0 and
  // +amplitude at x1; a vertical drive's right of it, -amplitude at y1 and +amplitude at y0.
  PixelRect gauge;
  float labelBaseline = 0.0f;  // the time, phase and displacement, above the tile
};

struct ContactSheetLayout {
  int width = 0, height = 0;
  TextPixels text{};  // sized as the frames' text
  bool verticalGauges = false;
  std::vector<ContactSheetTile> tiles;  // four to a row, in time order
  PixelRect colourBar;                  // right of the tiles; empty unless coloured by speed
  float captionBaseline = 0.0f;         // the first of two lines under the tiles
};

// Tiles half the frames' width, of the cavity's aspect in the view (tileAspect).
ContactSheetLayout contactSheetLayout(const std::vector<std::size_t>& frames, double tileAspect,
                                      int driveAxis, const RenderSettings& settings);

// The labels, gauges, colour bar and caption of the sheet; `trace` gives the gauges' amplitude.
Marks contactSheetMarks(const ContactSheetLayout& layout, const Trajectory& t,
                        const CavityTrace& trace, const RenderSettings& settings, float speedScale);

}  // namespace granudamp

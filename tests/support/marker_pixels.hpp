#pragma once
// The marks' red (overlay.hpp's kMarker) found in rendered images: a contact sheet's gauge
// markers and the trace strip's cursor, in PNGs and in screenshots of the video.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "png_io.hpp"

namespace granudamp::testing {

// The marker's red: `loose` for a video frame, whose encoding shifts colours (chroma at half
// resolution), else as drawn (edges blended with the background do not count).
inline bool markerRed(const std::uint8_t* p, bool loose) {
  const int lead = p[0] - std::max(p[1], p[2]);
  return loose ? lead > 70 : p[0] > 150 && lead > 100;
}

struct RedPixels {
  double column = 0.0, row = 0.0;  // their mean
  int count = 0;
};

// The red pixels within the columns [x0, x1] and rows [y0, y1], clipped to the image.
inline RedPixels redPixelsIn(const Image& image, int x0, int y0, int x1, int y1,
                             bool loose = false) {
  RedPixels red;
  for (int y = std::max(0, y0); y <= std::min(image.height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(image.width - 1, x1); ++x) {
      if (!markerRed(image.pixel(x, y), loose)) continue;
      red.column += x;
      red.row += y;
      ++red.count;
    }
  }
  if (red.count > 0) {
    red.column /= red.count;
    red.row /= red.count;
  }
  return red;
}

// The column of the trace strip's cursor in a frame drawn at (left, top) of `image`, `plot`
// being the strip's plot (x0, y0, x1, y1) in the frame (frames.json's trace.plot): the column
// of the plot with the most red, refined to the red's mean column within 3 pixels of it; -1
// when no column is red over 60% of the plot's height.
inline double cursorColumn(const Image& image, int left, int top, const std::vector<float>& plot,
                           bool loose) {
  const int y0 = top + static_cast<int>(plot[1]), y1 = top + static_cast<int>(plot[3]);
  int best = -1, bestCount = 0;
  for (int x = left + static_cast<int>(plot[0]); x < left + static_cast<int>(plot[2]); ++x) {
    const int count = redPixelsIn(image, x, y0, x, y1, loose).count;
    if (count > bestCount) {
      bestCount = count;
      best = x;
    }
  }
  if (bestCount < 0.6 * (plot[3] - plot[1])) return -1.0;
  return redPixelsIn(image, best - 3, y0, best + 3, y1, loose).column - left;
}

}  // namespace granudamp::testing

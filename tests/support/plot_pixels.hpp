#pragma once
// A plot's PNG (report/plot) checked against its script (plot_script.hpp): every error bar's
// caps drawn where the axes put the interval's ends, wider than the marker.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "plot.hpp"
#include "plot_script.hpp"
#include "png_io.hpp"

namespace granudamp_test {

// The script's axes as a PlotSpec, for plotPixel.
inline granudamp::PlotSpec frameOf(const PlotScript& script) {
  granudamp::PlotSpec frame;
  frame.width = script.width;
  frame.height = script.height;
  frame.xMin = script.xMin;
  frame.xMax = script.xMax;
  frame.yMin = script.yMin;
  frame.yMax = script.yMax;
  frame.xLog = script.xLog;
  frame.yLog = script.yLog;
  return frame;
}

// Whether the pixel shows `colour` ("#rrggbb") covering at least half of it: an antialiased
// edge is the colour blended toward the white background.
inline bool shows(const granudamp::Image& image, int column, int row, const std::string& colour) {
  if (column < 0 || row < 0 || column >= image.width || row >= image.height) return false;
  const std::uint8_t* p = image.pixel(column, row);
  const long c = std::strtol(colour.c_str() + 1, nullptr, 16);
  const double want[3] = {double(c >> 16 & 255), double(c >> 8 & 255), double(c & 255)};
  // The coverage a that best blends white into the colour, and how far the pixel is from it.
  double num = 0.0, den = 0.0;
  for (int k = 0; k < 3; ++k) {
    num += (255.0 - p[k]) * (255.0 - want[k]);
    den += (255.0 - want[k]) * (255.0 - want[k]);
  }
  const double a = num / den;
  double off = 0.0;
  for (int k = 0; k < 3; ++k) off = std::max(off, std::abs(p[k] - (255.0 - a * (255.0 - want[k]))));
  return a >= 0.5 && off <= 40.0;
}

// Whether a cap of `colour` crosses the row within a pixel of `at`, seen on both sides of a
// marker there: 7 to 9 pixels from its centre (the widest marker reaches 6, a cap 10).
inline bool capAt(const granudamp::Image& image, granudamp::Pixel at, const std::string& colour) {
  const int column = static_cast<int>(std::lround(at.column));
  for (int dr = -1; dr <= 1; ++dr) {
    const int row = static_cast<int>(std::lround(at.row)) + dr;
    bool all = true;
    for (const int dc : {-9, -8, -7, 7, 8, 9}) all = all && shows(image, column + dc, row, colour);
    if (all) return true;
  }
  return false;
}

// Each bar of `drawn` in the PNG: both caps where the axes put the interval's ends, each
// kErrorBarCapPixels wide and centred on the point. what: the plot and curve, for messages.
inline void expectCapsDrawn(const granudamp::Image& image, const PlotScript& script,
                            const ScriptSeries& drawn, const std::string& what) {
  const granudamp::PlotSpec frame = frameOf(script);
  for (std::size_t i = 0; i < drawn.rows.size(); ++i) {
    const ScriptRow& r = drawn.rows[i];
    if (std::isnan(r.low)) continue;
    for (const double end : {r.low, r.high}) {
      const granudamp::Pixel left = granudamp::plotPixel(frame, r.capLeft, end);
      const granudamp::Pixel right = granudamp::plotPixel(frame, r.capRight, end);
      EXPECT_NEAR(right.column - left.column, granudamp::kErrorBarCapPixels, 1e-6) << what;
      EXPECT_NEAR((left.column + right.column) / 2.0,
                  granudamp::plotPixel(frame, r.x, end).column, 1e-6) << what;
      EXPECT_TRUE(capAt(image, granudamp::plotPixel(frame, r.x, end), drawn.colour))
          << what << ", point " << i << " (x " << r.x << "): no cap at " << end << ", row "
          << granudamp::plotPixel(frame, r.x, end).row;
    }
  }
}

}  // namespace granudamp_test

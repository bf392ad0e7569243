#pragma once
// Flat marks over a drawn image, in pixels (x right, y down): filled shapes and text. A frame's
// lines, colour bar and trace strip and a contact sheet's labels, gauges and caption are made
// of them; FrameRenderer lays the text out with its glyph atlases and draws it all in one pass.
#include <array>
#include <string>
#include <vector>

#include "glyph_atlas.hpp"

namespace granudamp {

using Rgba = std::array<float, 4>;

inline constexpr Rgba kInk{0.1f, 0.1f, 0.12f, 1.0f};
// The cursor of the trace strip and the marker of a contact sheet's gauge: a red no colour
// map, particle colour or other mark uses.
inline constexpr Rgba kMarker{0.85f, 0.12f, 0.10f, 1.0f};

// "+1.23 mm": a displacement (m) as the marks write it.
std::string signedMillimetres(double metres);

struct PixelRect {
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

enum class TextSize { Normal, Small };
enum class Anchor { Left, Centre, Right };  // the part of the text that x places

struct Marks {
  struct Text {
    std::string text;
    float x = 0.0f, baseline = 0.0f;
    TextSize size = TextSize::Normal;
    Anchor anchor = Anchor::Left;
    Rgba colour = kInk;
  };
  std::vector<GlyphQuadVertex> shapes;  // untextured triangles, drawn before the text
  std::vector<Text> texts;

  void rectangle(const PixelRect& r, const Rgba& colour);
  // A straight stroke of the thickness from (x0, y0) to (x1, y1).
  void segment(float x0, float y0, float x1, float y1, float thickness, const Rgba& colour);
  void text(const std::string& text, float x, float baseline, TextSize size,
            Anchor anchor = Anchor::Left, const Rgba& colour = kInk);
};

}  // namespace granudamp

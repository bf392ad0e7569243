#include "overlay.hpp"

#include <cmath>
#include <cstdio>

namespace granudamp {

std::string signedMillimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.2f mm", 1e3 * metres);
  return text;
}

void Marks::rectangle(const PixelRect& r, const Rgba& colour) {
  const auto corner = [&](float x, float y) {
    return GlyphQuadVertex{x, y, colour[0], colour[1], colour[2], colour[3], 0.0f, 0.0f};
  };
  const GlyphQuadVertex a = corner(r.x0, r.y0), b = corner(r.x1, r.y0), c = corner(r.x1, r.y1),
                        d = corner(r.x0, r.y1);
  shapes.insert(shapes.end(), {a, b, c, a, c, d});
}

void Marks::segment(float x0, float y0, float x1, float y1, float thickness, const Rgba& colour) {
  const float length = std::hypot(x1 - x0, y1 - y0);
  if (length <= 0.0f) return;
  // Half the thickness across the stroke's direction.
  const float nx = -(y1 - y0) / length * 0.5f * thickness,
              ny = (x1 - x0) / length * 0.5f * thickness;
  const auto corner = [&](float x, float y) {
    return GlyphQuadVertex{x, y, colour[0], colour[1], colour[2], colour[3], 0.0f, 0.0f};
  };
  const GlyphQuadVertex a = corner(x0 + nx, y0 + ny), b = corner(x1 + nx, y1 + ny),
                        c = corner(x1 - nx, y1 - ny), d = corner(x0 - nx, y0 - ny);
  shapes.insert(shapes.end(), {a, b, c, a, c, d});
}

void Marks::text(const std::string& text, float x, float baseline, TextSize size, Anchor anchor,
                 const Rgba& colour) {
  texts.push_back(Text{text, x, baseline, size, anchor, colour});
}

}  // namespace granudamp

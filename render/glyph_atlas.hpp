#pragma once
// Text through FreeType: printable ASCII rasterized once into one texture; strings become
// textured quads in pixel coordinates.
#include <array>
#include <string>
#include <vector>

namespace granudamp {

struct GlyphQuadVertex {
  float x, y;        // pixels, y down
  float r, g, b, a;  // colour
  float u, v;        // atlas coordinates
};

class GlyphAtlas {
 public:
  // Loads the font (GRANUDAMP_FONT, else DejaVu Sans from fonts-dejavu-core) at pixelSize.
  // Needs a current GL context; throws RenderError.
  explicit GlyphAtlas(int pixelSize);
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  // Appends two triangles per glyph; (x, y) is the left end of the baseline.
  void layout(const std::string& text, float x, float y, const std::array<float, 4>& colour,
              std::vector<GlyphQuadVertex>& out) const;
  float width(const std::string& text) const;
  int lineHeight() const { return lineHeight_; }
  unsigned texture() const { return texture_; }
  static std::string fontPath();

 private:
  struct Glyph {
    float u0, v0, u1, v1;
    int width, height, left, top, advance;
  };
  std::array<Glyph, 128> glyphs_{};
  unsigned texture_ = 0;
  int lineHeight_ = 0;
};

}  // namespace granudamp

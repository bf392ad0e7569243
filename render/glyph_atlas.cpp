#define GL_GLEXT_PROTOTYPES
#include "glyph_atlas.hpp"

#include <GL/gl.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <filesystem>

#include "offscreen_context.hpp"

namespace granudamp {

std::string GlyphAtlas::fontPath() {
  if (const char* env = std::getenv("GRANUDAMP_FONT")) return env;
  for (const char* candidate : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                "/usr/share/fonts/TTF/DejaVuSans.ttf",
                                "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
    if (std::filesystem::exists(candidate)) return candidate;
  }
  throw RenderError(
      "no font found: install fonts-dejavu-core or set GRANUDAMP_FONT to a .ttf file");
}

GlyphAtlas::GlyphAtlas(int pixelSize) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library)) throw RenderError("FreeType could not start");
  FT_Face face = nullptr;
  const std::string path = fontPath();
  if (FT_New_Face(library, path.c_str(), 0, &face)) {
    FT_Done_FreeType(library);
    throw RenderError(path + ": FreeType cannot load this font");
  }
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize));
  lineHeight_ = static_cast<int>(face->size->metrics.height >> 6);

  // 96 glyphs in a 12 x 8 grid of cells twice the pixel size (room for any glyph and a
  // border), so the texture stays within GL limits up to 680-pixel text.
  const int cell = pixelSize * 2;
  constexpr int kColumns = 12;
  const int atlasWidth = cell * kColumns, atlasHeight = cell * 8;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(atlasWidth) * atlasHeight, 0);
  for (int c = 32; c < 128; ++c) {
    if (FT_Load_Char(face, static_cast<FT_ULong>(c), FT_LOAD_RENDER)) continue;
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    const int x0 = ((c - 32) % kColumns) * cell + 1;
    const int y0 = ((c - 32) / kColumns) * cell + 1;
    const int w = std::min(static_cast<int>(bitmap.width), cell - 2);
    const int h = std::min(static_cast<int>(bitmap.rows), cell - 2);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        pixels[static_cast<std::size_t>(y0 + y) * atlasWidth + x0 + x] =
            bitmap.buffer[y * bitmap.pitch + x];
      }
    }
    Glyph& g = glyphs_[c];
    const float aw = static_cast<float>(atlasWidth), ah = static_cast<float>(atlasHeight);
    g.u0 = static_cast<float>(x0) / aw;
    g.v0 = static_cast<float>(y0) / ah;
    g.u1 = static_cast<float>(x0 + w) / aw;
    g.v1 = static_cast<float>(y0 + h) / ah;
    g.width = w;
    g.height = h;
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    g.advance = static_cast<int>(face->glyph->advance.x >> 6);
  }
  FT_Done_Face(face);
  FT_Done_FreeType(library);

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlasWidth, atlasHeight, 0, GL_RED, GL_UNSIGNED_BYTE,
               pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

GlyphAtlas::~GlyphAtlas() { glDeleteTextures(1, &texture_); }

void GlyphAtlas::layout(const std::string& text, float x, float y,
                        const std::array<float, 4>& colour,
                        std::vector<GlyphQuadVertex>& out) const {
  for (const char ch : text) {
    const int c = static_cast<unsigned char>(ch) < 128 ? ch : '?';
    const Glyph& g = glyphs_[c];
    const float left = x + static_cast<float>(g.left), top = y - static_cast<float>(g.top);
    const float right = left + static_cast<float>(g.width), bottom = top + static_cast<float>(g.height);
    const auto vertex = [&](float px, float py, float u, float v) {
      out.push_back({px, py, colour[0], colour[1], colour[2], colour[3], u, v});
    };
    if (g.width > 0) {
      vertex(left, top, g.u0, g.v0);
      vertex(right, top, g.u1, g.v0);
      vertex(right, bottom, g.u1, g.v1);
      vertex(left, top, g.u0, g.v0);
      vertex(right, bottom, g.u1, g.v1);
      vertex(left, bottom, g.u0, g.v1);
    }
    x += static_cast<float>(g.advance);
  }
}

float GlyphAtlas::width(const std::string& text) const {
  float w = 0.0f;
  for (const char ch : text) {
    w += static_cast<float>(glyphs_[static_cast<unsigned char>(ch) < 128 ? ch : '?'].advance);
  }
  return w;
}

}  // namespace granudamp

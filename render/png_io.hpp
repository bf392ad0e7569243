#pragma once
// PNG files through libpng, its error handling hidden here (errors become RenderError).
#include <cstdint>
#include <string>
#include <vector>

namespace granudamp {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 at the top
  std::uint8_t* pixel(int x, int y) { return &rgba[4 * (static_cast<std::size_t>(y) * width + x)]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[4 * (static_cast<std::size_t>(y) * width + x)];
  }
};

// zlib level 1 with the UP filter: encoding at the default level costs more than rendering.
void writePng(const std::string& path, const Image& image);
Image readPng(const std::string& path);

}  // namespace granudamp

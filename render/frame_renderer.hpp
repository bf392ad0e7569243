#pragma once
// Draws one frame of particles in the cavity into an offscreen, 4x multisampled framebuffer
// and reads it back. Spheres are ray-cast impostors (one camera-facing quad each, depth
// written per fragment), smoothed by alpha-to-coverage from their analytic edge coverage.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "png_io.hpp"
#include "view.hpp"

namespace granudamp {

struct ColourBar {
  bool shown = false;
  float min = 0.0f, max = 1.0f;  // value range of the colour map
  std::string label;             // e.g. "speed rel. to cavity (m/s)"
};

// What one frame shows. Arrays hold `count` particles: positions xyz (m, lab frame), radii,
// colours rgb in [0, 1], orientations as quaternions (w, x, y, z).
struct FrameScene {
  int count = 0;
  const float* positions = nullptr;
  const float* radii = nullptr;
  const float* colours = nullptr;
  const float* orientations = nullptr;  // null: no orientation marks
  double cavityDisplacement = 0.0;      // m, along driveAxis
  int driveAxis = 0;                    // 0: x (horizontal drive), 1: y (vertical)
  double length = 0.0, height = 0.0, width = 0.0;  // m
  double motionMin = 0.0, motionMax = 0.0;  // m, range of the displacement over the sequence
  std::vector<std::string> lines;                  // text, top left
  ColourBar colourBar;
};

// The camera a frame of `scene` is drawn with: the cavity and its motion range, framed.
Camera frameCamera(const FrameScene& scene, ViewChoice view, int width, int height);

// The colour map used for speeds (perceptually ordered, dark blue to yellow), t in [0, 1].
std::array<float, 3> colourMap(float t);

class FrameRenderer {
 public:
  // Needs a current OffscreenContext. Throws RenderError.
  FrameRenderer(int width, int height, ViewChoice view);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  Image render(const FrameScene& scene);
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granudamp

#pragma once
// Draws one frame of particles in the cavity into an offscreen, 4x multisampled framebuffer
// and reads it back. Spheres are ray-cast impostors (one camera-facing quad each, depth
// written per fragment), smoothed by alpha-to-coverage from their analytic edge coverage.
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cavity_trace.hpp"
#include "overlay.hpp"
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
  const CavityTrace* trace = nullptr;  // with one, a strip under the frame plots it
  double time = 0.0;                   // s, the frame's: the strip's cursor
};

// A frame's parts: the scene on top, and with a trace the strip under it, whose plot spans
// the trace's time range left to right and +-amplitude bottom to top.
struct FrameLayout {
  PixelRect scene, strip, plot;  // strip and plot empty without a trace
};
FrameLayout frameLayout(int width, int height, bool withTrace);

// The camera a frame's scene is drawn with: the cavity and its motion range, framed in a
// scene area of width x height, with room above for the lines and right for the colour bar.
Camera frameCamera(const FrameScene& scene, ViewChoice view, int width, int height);
// A contact sheet's tile: the cavity fills it, followed where it has moved (the tile's gauge
// shows the displacement).
Camera tileCamera(const FrameScene& scene, ViewChoice view, int width, int height);
// Width over height of a tile of the scene's cavity in the view.
double tileAspect(const FrameScene& scene, ViewChoice view);

// The colour map used for speeds (perceptually ordered, dark blue to yellow), t in [0, 1].
std::array<float, 3> colourMap(float t);

// The colour map as a vertical bar filling `bar`, its maximum at the top, the range's ends
// written right of it in small text of line height smallLine (the caller labels the bar).
void addColourBar(Marks& marks, const PixelRect& bar, float min, float max, float smallLine);

// Text sizes (pixels) for an image of the given height: a frame's, or the frame height a
// contact sheet is made for.
struct TextPixels {
  int normal, small;
  // Room a line of each takes (DejaVu Sans's line height is 1.16 of its size), for layouts
  // made before any font is loaded.
  float normalLine() const { return lineOf(normal); }
  float smallLine() const { return lineOf(small); }
  static float lineOf(int pixels) { return std::ceil(1.2f * static_cast<float>(pixels)); }
};
TextPixels textPixelsFor(int height);

class FrameRenderer {
 public:
  // Needs a current OffscreenContext. Throws RenderError.
  FrameRenderer(int width, int height, ViewChoice view);
  FrameRenderer(int width, int height, ViewChoice view, TextPixels text);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // One frame: frameLayout's parts, the scene's lines and colour bar.
  Image render(const FrameScene& scene);

  // A composed image (a contact sheet): clear(), then each scene drawn into its rectangle
  // with its camera (its lines, colour bar and trace ignored), then finish() draws the marks
  // over everything and reads the image back.
  void clear();
  void drawScene(const FrameScene& scene, const Camera& camera, const PixelRect& where);
  Image finish(const Marks& marks);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granudamp

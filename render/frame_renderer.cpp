#define GL_GLEXT_PROTOTYPES
#include "frame_renderer.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "gl_program.hpp"
#include "glyph_atlas.hpp"
#include "number_format.hpp"
#include "offscreen_context.hpp"
#include "shaders.hpp"

namespace granudamp {

std::array<float, 3> colourMap(float t) {
  // Viridis, sampled at 9 points and interpolated linearly.
  static const float stops[9][3] = {{0.267f, 0.005f, 0.329f}, {0.278f, 0.175f, 0.483f},
                                    {0.229f, 0.322f, 0.546f}, {0.173f, 0.449f, 0.558f},
                                    {0.128f, 0.567f, 0.551f}, {0.153f, 0.683f, 0.503f},
                                    {0.369f, 0.789f, 0.383f}, {0.678f, 0.864f, 0.190f},
                                    {0.993f, 0.906f, 0.144f}};
  const float x = std::clamp(t, 0.0f, 1.0f) * 8.0f;
  const int i = std::min(static_cast<int>(x), 7);
  const float f = x - static_cast<float>(i);
  return {stops[i][0] + f * (stops[i + 1][0] - stops[i][0]),
          stops[i][1] + f * (stops[i + 1][1] - stops[i][1]),
          stops[i][2] + f * (stops[i + 1][2] - stops[i][2])};
}

namespace {

double boxPad(const FrameScene& s) { return std::max(s.length, s.height) * 0.02; }

// The cavity over the displacements [from, to] along the drive's axis, padded along it.
void motionBox(const FrameScene& s, double from, double to, Eigen::Vector3d& low,
               Eigen::Vector3d& high) {
  low = Eigen::Vector3d::Zero();
  high = Eigen::Vector3d(s.length, s.height, s.width);
  low[s.driveAxis] += from - boxPad(s);
  high[s.driveAxis] += to + boxPad(s);
}

// A tile's box: the cavity displaced by `at`, padded all round, so that a tile that fits it
// tightly still shows its edges.
void tileBox(const FrameScene& s, double at, Eigen::Vector3d& low, Eigen::Vector3d& high) {
  motionBox(s, at, at, low, high);
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == s.driveAxis) continue;
    low[axis] -= boxPad(s);
    high[axis] += boxPad(s);
  }
}

}  // namespace

TextPixels textPixelsFor(int height) {
  return {std::max(10, height / 30), std::max(9, height / 40)};
}

FrameLayout frameLayout(int width, int height, bool withTrace) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  FrameLayout layout;
  layout.scene = {0.0f, 0.0f, w, h};
  if (!withTrace) return layout;
  // Tall enough for the plot and a line of labels under it, however small the frame.
  const TextPixels text = textPixelsFor(height);
  const float small = static_cast<float>(text.small), line = text.smallLine();
  const float stripHeight = std::round(std::max(0.22f * h, 3.2f * line));
  const PixelRect strip{0.0f, h - stripHeight, w, h};
  const PixelRect plot{0.02f * h + 6.0f * small, strip.y0 + 0.5f * line, w - 0.02f * h,
                       h - 1.4f * line};
  if (plot.width() < 8.0f || plot.height() < 4.0f || strip.y0 < 0.25f * h) return layout;
  layout.scene.y1 = strip.y0;
  layout.strip = strip;
  layout.plot = plot;
  return layout;
}

Camera frameCamera(const FrameScene& s, ViewChoice view, int width, int height) {
  // The cavity fills the left 84% of the image; the right keeps the colour bar clear.
  constexpr float kUsed = 0.84f;
  Eigen::Vector3d low, high;
  motionBox(s, s.motionMin, s.motionMax, low, high);
  Camera c = frameCavity(view, low, high,
                         kUsed * static_cast<double>(width) / static_cast<double>(height), 1.3);
  Eigen::Matrix4f squeeze = Eigen::Matrix4f::Identity();
  squeeze(0, 0) = kUsed;
  squeeze(0, 3) = kUsed - 1.0f;  // x_clip' = kUsed x_clip - (1 - kUsed) w_clip
  c.projection = squeeze * c.projection;
  return c;
}

Camera tileCamera(const FrameScene& s, ViewChoice view, int width, int height) {
  Eigen::Vector3d low, high;
  tileBox(s, s.cavityDisplacement, low, high);
  return frameCavity(view, low, high, static_cast<double>(width) / static_cast<double>(height),
                     1.0);
}

double tileAspect(const FrameScene& s, ViewChoice view) {
  Eigen::Vector3d low, high;
  tileBox(s, 0.0, low, high);
  return filledAspect(view, low, high);
}

void addColourBar(Marks& marks, const PixelRect& bar, float min, float max, float smallLine) {
  const int segments = 32;
  for (int k = 0; k < segments; ++k) {
    const float t0 = static_cast<float>(k) / static_cast<float>(segments);
    const float t1 = static_cast<float>(k + 1) / static_cast<float>(segments);
    const auto c0 = colourMap(t0), c1 = colourMap(t1);
    const float ya = bar.y0 + bar.height() * (1 - t0), yb = bar.y0 + bar.height() * (1 - t1);
    const GlyphQuadVertex a{bar.x0, ya, c0[0], c0[1], c0[2], 1, 0, 0},
        b{bar.x1, ya, c0[0], c0[1], c0[2], 1, 0, 0}, cc{bar.x1, yb, c1[0], c1[1], c1[2], 1, 0, 0},
        d{bar.x0, yb, c1[0], c1[1], c1[2], 1, 0, 0};
    marks.shapes.insert(marks.shapes.end(), {a, b, cc, a, cc, d});
  }
  const float labelX = bar.x1 + 0.3f * bar.width();
  marks.text(formatValue(max, 3), labelX, bar.y0 + 0.3f * smallLine, TextSize::Small);
  marks.text(formatValue(min, 3), labelX, bar.y1 + 0.3f * smallLine, TextSize::Small);
}

namespace {

// The strip under a frame: the trace's displacement against time, the excitation's periods
// marked, and the cursor at the frame's time.
void addTraceStrip(Marks& marks, const PixelRect& p, const FrameScene& s, float smallLine,
                   int height) {
  const CavityTrace& trace = *s.trace;
  const float h = static_cast<float>(height);
  const double t0 = trace.time.front(), span = std::max(trace.time.back() - t0, 1e-12);
  const auto column = [&](double t) {
    return p.x0 + static_cast<float>((t - t0) / span) * p.width();
  };
  const auto row = [&](double x) {
    return p.y0 + 0.5f * p.height() * (1.0f - static_cast<float>(x / trace.amplitude));
  };
  const Rgba rule{0.80f, 0.81f, 0.83f, 1.0f};
  marks.rectangle({p.x0 - 1.0f, p.y0 - 1.0f, p.x1 + 1.0f, p.y1 + 1.0f}, rule);
  marks.rectangle(p, {1.0f, 1.0f, 1.0f, 1.0f});
  marks.segment(p.x0, row(0.0), p.x1, row(0.0), 1.0f, rule);
  if (trace.period > 0.0) {
    for (double n = std::ceil(t0 / trace.period); n * trace.period < t0 + span; ++n) {
      marks.segment(column(n * trace.period), p.y0, column(n * trace.period), p.y1, 1.0f, rule);
    }
  }
  const float stroke = std::max(1.5f, h / 360.0f);
  for (std::size_t k = 1; k < trace.time.size(); ++k) {
    marks.segment(column(trace.time[k - 1]), row(trace.displacement[k - 1]), column(trace.time[k]),
                  row(trace.displacement[k]), stroke, kInk);
  }
  const float cursor = column(s.time), thick = std::max(2.0f, h / 300.0f);
  marks.segment(cursor, p.y0, cursor, p.y1, thick, kMarker);
  const float dot = 1.5f * thick, y = row(s.cavityDisplacement);
  marks.rectangle({cursor - dot, y - dot, cursor + dot, y + dot}, kMarker);
  const char* axis = s.driveAxis == 1 ? "y" : "x";
  const float gap = 0.3f * smallLine;
  marks.text(signedMillimetres(trace.amplitude), p.x0 - gap, p.y0 + 0.8f * smallLine,
             TextSize::Small, Anchor::Right);
  marks.text(axis, p.x0 - gap, 0.5f * (p.y0 + p.y1) + 0.4f * smallLine, TextSize::Small,
             Anchor::Right);
  marks.text(signedMillimetres(-trace.amplitude), p.x0 - gap, p.y1, TextSize::Small, Anchor::Right);
  const float below = p.y1 + 1.05f * smallLine;
  marks.text(formatFixed(t0, 4) + " s", p.x0, below, TextSize::Small);
  marks.text(formatFixed(t0 + span, 4) + " s", p.x1, below, TextSize::Small, Anchor::Right);
  marks.text(std::string("cavity ") + axis + "(t) (" + trace.source + "), red: this frame",
             0.5f * (p.x0 + p.x1), below, TextSize::Small, Anchor::Centre);
}

}  // namespace

struct FrameRenderer::Impl {
  int width, height;
  ViewChoice view;
  GLuint msaaFbo = 0, msaaColour = 0, msaaDepth = 0, resolveFbo = 0, resolveColour = 0;
  GLuint sphereProgram = 0, flatProgram = 0, overlayProgram = 0;
  GLuint sphereVao = 0, cornerVbo = 0, instanceVbo = 0;
  GLuint boxVao = 0, boxVbo = 0, overlayVao = 0, overlayVbo = 0;
  std::unique_ptr<GlyphAtlas> text, smallText;
  std::vector<float> instances, depth;
  std::vector<int> order;

  Impl(int w, int h, ViewChoice v, TextPixels textPixels) : width(w), height(h), view(v) {
    MaskedFloatingPointTraps masked;
    createFramebuffers(w, h);
    sphereProgram = linkProgram(shaders::kSphereVertex, shaders::kSphereFragment);
    flatProgram = linkProgram(shaders::kFlatVertex, shaders::kFlatFragment);
    overlayProgram = linkProgram(shaders::kOverlayVertex, shaders::kOverlayFragment);
    createVertexArrays();
    text = std::make_unique<GlyphAtlas>(textPixels.normal);
    smallText = std::make_unique<GlyphAtlas>(textPixels.small);
  }

  // Drawing goes to a multisampled framebuffer, resolved into a plain one to be read back.
  void createFramebuffers(int w, int h) {
    constexpr int kSamples = 4;
    glGenRenderbuffers(1, &msaaColour);
    glBindRenderbuffer(GL_RENDERBUFFER, msaaColour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, w, h);
    glGenRenderbuffers(1, &msaaDepth);
    glBindRenderbuffer(GL_RENDERBUFFER, msaaDepth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, w, h);
    glGenFramebuffers(1, &msaaFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaaDepth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("the multisampled framebuffer is incomplete (size " + std::to_string(w) +
                        "x" + std::to_string(h) + ")");
    }
    glGenRenderbuffers(1, &resolveColour);
    glBindRenderbuffer(GL_RENDERBUFFER, resolveColour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &resolveFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColour);
  }

  // Spheres: a unit quad's corners, per-instance centre and radius, colour, orientation.
  // The cavity: positions only. The overlay: GlyphQuadVertex (position, colour, texture).
  void createVertexArrays() {
    glGenVertexArrays(1, &sphereVao);
    glBindVertexArray(sphereVao);
    const float corners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glGenBuffers(1, &cornerVbo);
    glBindBuffer(GL_ARRAY_BUFFER, cornerVbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glGenBuffers(1, &instanceVbo);
    glBindBuffer(GL_ARRAY_BUFFER, instanceVbo);
    const GLsizei stride = 11 * sizeof(float);
    const int sizes[3] = {4, 3, 4};
    std::size_t offset = 0;
    for (GLuint a = 1; a <= 3; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, sizes[a - 1], GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(offset * sizeof(float)));
      glVertexAttribDivisor(a, 1);
      offset += static_cast<std::size_t>(sizes[a - 1]);
    }

    glGenVertexArrays(1, &boxVao);
    glBindVertexArray(boxVao);
    glGenBuffers(1, &boxVbo);
    glBindBuffer(GL_ARRAY_BUFFER, boxVbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);

    glGenVertexArrays(1, &overlayVao);
    glBindVertexArray(overlayVao);
    glGenBuffers(1, &overlayVbo);
    glBindBuffer(GL_ARRAY_BUFFER, overlayVbo);
    const GLsizei overlayStride = sizeof(GlyphQuadVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, overlayStride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, overlayStride,
                          reinterpret_cast<const void*>(2 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, overlayStride,
                          reinterpret_cast<const void*>(6 * sizeof(float)));
    glBindVertexArray(0);
  }

  ~Impl() {
    MaskedFloatingPointTraps masked;
    const GLuint buffers[] = {cornerVbo, instanceVbo, boxVbo, overlayVbo};
    glDeleteBuffers(4, buffers);
    const GLuint arrays[] = {sphereVao, boxVao, overlayVao};
    glDeleteVertexArrays(3, arrays);
    glDeleteProgram(sphereProgram);
    glDeleteProgram(flatProgram);
    glDeleteProgram(overlayProgram);
    const GLuint fbos[] = {msaaFbo, resolveFbo};
    glDeleteFramebuffers(2, fbos);
    const GLuint rbos[] = {msaaColour, msaaDepth, resolveColour};
    glDeleteRenderbuffers(3, rbos);
  }

  // The walls facing away from the camera (seen from inside) lie behind every particle, so
  // they are drawn first, opaque, in a tint pre-blended with the background; the walls in
  // front are cut away. Then the spheres, then the edges over both.
  void uploadCavity(const FrameScene& s) {
    const float L = static_cast<float>(s.length), H = static_cast<float>(s.height),
                W = static_cast<float>(s.width);
    const float c[8][3] = {{0, 0, 0}, {L, 0, 0}, {L, H, 0}, {0, H, 0},
                           {0, 0, W}, {L, 0, W}, {L, H, W}, {0, H, W}};
    std::vector<float> v;
    const auto put = [&](int k) { v.insert(v.end(), c[k], c[k] + 3); };
    // Counter-clockwise seen from outside; the floor first (it gets its own tint).
    const int faces[6][4] = {{0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1},
                             {4, 5, 6, 7}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    for (const auto& f : faces) {
      for (const int k : {f[0], f[1], f[2], f[0], f[2], f[3]}) put(k);
    }
    const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                              {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) {
      put(e[0]);
      put(e[1]);
    }
    glBindVertexArray(boxVao);
    glBindBuffer(GL_ARRAY_BUFFER, boxVbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
                 GL_STREAM_DRAW);
  }

  void useFlat(const FrameScene& s, const Eigen::Matrix4f& viewProjection) {
    glUseProgram(flatProgram);
    glUniformMatrix4fv(glGetUniformLocation(flatProgram, "viewProjection"), 1, GL_FALSE,
                       viewProjection.data());
    Eigen::Vector3f offset = Eigen::Vector3f::Zero();
    offset[s.driveAxis] = static_cast<float>(s.cavityDisplacement);
    glUniform3f(glGetUniformLocation(flatProgram, "offset"), offset.x(), offset.y(), offset.z());
    glBindVertexArray(boxVao);
  }

  void drawBackWalls(const FrameScene& s, const Eigen::Matrix4f& viewProjection) {
    useFlat(s, viewProjection);
    const GLint colour = glGetUniformLocation(flatProgram, "colour");
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glDepthMask(GL_FALSE);
    glUniform4f(colour, 0.80f, 0.82f, 0.86f, 1.0f);  // floor
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glUniform4f(colour, 0.91f, 0.93f, 0.95f, 1.0f);  // walls
    glDrawArrays(GL_TRIANGLES, 6, 30);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
  }

  void drawEdges(const FrameScene& s, const Eigen::Matrix4f& viewProjection) {
    useFlat(s, viewProjection);
    glUniform4f(glGetUniformLocation(flatProgram, "colour"), 0.15f, 0.18f, 0.25f, 1.0f);
    glDrawArrays(GL_LINES, 36, 24);
  }

  // A frame's marks: its lines top left, the colour bar in the top-right corner with its
  // range and label, the trace strip.
  Marks frameMarks(const FrameScene& s, const FrameLayout& layout) const {
    Marks marks;
    const float h = static_cast<float>(height), w = static_cast<float>(width);
    float y = static_cast<float>(text->lineHeight()) * 1.1f;
    for (const std::string& line : s.lines) {
      marks.text(line, 0.02f * h, y, TextSize::Normal);
      y += static_cast<float>(text->lineHeight());
    }
    const float smallLine = static_cast<float>(smallText->lineHeight());
    if (s.colourBar.shown) {
      const PixelRect bar{w - 0.1f * h - 0.025f * h, 0.08f * h, w - 0.1f * h, 0.38f * h};
      addColourBar(marks, bar, s.colourBar.min, s.colourBar.max, smallLine);
      marks.text(s.colourBar.label, w - 0.02f * h, bar.y1 + 1.5f * smallLine, TextSize::Small,
                 Anchor::Right);
    }
    if (s.trace && layout.plot.width() > 0.0f) {
      addTraceStrip(marks, layout.plot, s, smallLine, height);
    }
    return marks;
  }

  void drawMarks(const Marks& marks) {
    std::vector<GlyphQuadVertex> normal, small;
    for (const Marks::Text& t : marks.texts) {
      const GlyphAtlas& atlas = t.size == TextSize::Normal ? *text : *smallText;
      const float w = atlas.width(t.text);
      const float x = t.anchor == Anchor::Left    ? t.x
                      : t.anchor == Anchor::Right ? t.x - w
                                                  : t.x - 0.5f * w;
      atlas.layout(t.text, x, t.baseline, t.colour, t.size == TextSize::Normal ? normal : small);
    }
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(overlayProgram);
    glUniform2f(glGetUniformLocation(overlayProgram, "viewport"), static_cast<float>(width),
                static_cast<float>(height));
    glUniform1i(glGetUniformLocation(overlayProgram, "glyphs"), 0);
    const GLint textured = glGetUniformLocation(overlayProgram, "textured");
    glBindVertexArray(overlayVao);
    glBindBuffer(GL_ARRAY_BUFFER, overlayVbo);
    glActiveTexture(GL_TEXTURE0);
    const auto draw = [&](const std::vector<GlyphQuadVertex>& vertices, bool withTexture,
                          unsigned textureId) {
      if (vertices.empty()) return;
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GlyphQuadVertex)),
                   vertices.data(), GL_STREAM_DRAW);
      glUniform1i(textured, withTexture ? 1 : 0);
      glBindTexture(GL_TEXTURE_2D, textureId);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
    };
    draw(marks.shapes, false, text->texture());
    draw(normal, true, text->texture());
    draw(small, true, smallText->texture());
    glEnable(GL_DEPTH_TEST);
  }

  Image render(const FrameScene& s) {
    const FrameLayout layout = frameLayout(width, height, s.trace != nullptr);
    clear();
    drawScene(s,
              frameCamera(s, view, static_cast<int>(layout.scene.width()),
                          static_cast<int>(layout.scene.height())),
              layout.scene);
    return finish(frameMarks(s, layout));
  }

  // The scene in `where`, clipped to it.
  void drawScene(const FrameScene& s, const Camera& camera, const PixelRect& where) {
    MaskedFloatingPointTraps masked;
    const GLint x = static_cast<GLint>(where.x0), y = height - static_cast<GLint>(where.y1);
    const GLsizei w = static_cast<GLsizei>(where.width()), h = static_cast<GLsizei>(where.height());
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    const Eigen::Matrix4f viewProjection = camera.projection * camera.view;
    uploadCavity(s);
    drawBackWalls(s, viewProjection);
    if (s.count > 0) drawSpheres(s, camera);
    drawEdges(s, viewProjection);
    glDisable(GL_SCISSOR_TEST);
  }

  Image finish(const Marks& marks) {
    MaskedFloatingPointTraps masked;
    drawMarks(marks);
    return readBack();
  }

  void clear() {
    MaskedFloatingPointTraps masked;
    glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo);
    glViewport(0, 0, width, height);
    glClearColor(0.97f, 0.97f, 0.96f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_MULTISAMPLE);
    glDisable(GL_BLEND);
  }

  // One instance of 11 floats per sphere (centre, radius, colour, orientation), front to back,
  // so the early depth test rejects what is hidden.
  void fillInstances(const FrameScene& s, const Camera& camera) {
    order.resize(static_cast<std::size_t>(s.count));
    depth.resize(static_cast<std::size_t>(s.count));
    for (int i = 0; i < s.count; ++i) {
      order[static_cast<std::size_t>(i)] = i;
      const Eigen::Vector4f p(s.positions[3 * i], s.positions[3 * i + 1], s.positions[3 * i + 2], 1);
      depth[static_cast<std::size_t>(i)] = (camera.view * p).z();
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return depth[static_cast<std::size_t>(a)] > depth[static_cast<std::size_t>(b)];
    });
    instances.resize(static_cast<std::size_t>(s.count) * 11);
    for (int k = 0; k < s.count; ++k) {
      const int i = order[static_cast<std::size_t>(k)];
      float* d = &instances[static_cast<std::size_t>(k) * 11];
      d[0] = s.positions[3 * i];
      d[1] = s.positions[3 * i + 1];
      d[2] = s.positions[3 * i + 2];
      d[3] = s.radii[i];
      d[4] = s.colours[3 * i];
      d[5] = s.colours[3 * i + 1];
      d[6] = s.colours[3 * i + 2];
      for (int c = 0; c < 4; ++c) d[7 + c] = s.orientations ? s.orientations[4 * i + c] : (c == 0);
    }
  }

  void drawSpheres(const FrameScene& s, const Camera& camera) {
    fillInstances(s, camera);
    glDisable(GL_BLEND);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glUseProgram(sphereProgram);
    glUniformMatrix4fv(glGetUniformLocation(sphereProgram, "view"), 1, GL_FALSE, camera.view.data());
    glUniformMatrix4fv(glGetUniformLocation(sphereProgram, "projection"), 1, GL_FALSE,
                       camera.projection.data());
    const Eigen::Matrix3f rotation = camera.view.block<3, 3>(0, 0);
    glUniformMatrix3fv(glGetUniformLocation(sphereProgram, "viewRotation"), 1, GL_FALSE,
                       rotation.data());
    glUniform1i(glGetUniformLocation(sphereProgram, "orthographic"), camera.orthographic);
    glUniform1i(glGetUniformLocation(sphereProgram, "marks"), s.orientations != nullptr);
    glBindVertexArray(sphereVao);
    glBindBuffer(GL_ARRAY_BUFFER, instanceVbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                 instances.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, s.count);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  }

  // Resolves the multisampled frame and reads it back, opaque, row 0 at the top.
  Image readBack() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo);
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(4 * static_cast<std::size_t>(width) * height);
    std::vector<std::uint8_t> flipped(image.rgba.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
    const std::size_t row = 4 * static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {  // GL rows start at the bottom
      std::copy_n(&flipped[static_cast<std::size_t>(height - 1 - y) * row], row,
                  &image.rgba[static_cast<std::size_t>(y) * row]);
    }
    for (std::size_t k = 3; k < image.rgba.size(); k += 4) image.rgba[k] = 255;
    if (glGetError() != GL_NO_ERROR) throw RenderError("OpenGL reported an error while drawing");
    return image;
  }
};

FrameRenderer::FrameRenderer(int width, int height, ViewChoice view)
    : FrameRenderer(width, height, view, textPixelsFor(height)) {}
FrameRenderer::FrameRenderer(int width, int height, ViewChoice view, TextPixels text)
    : impl_(std::make_unique<Impl>(width, height, view, text)) {}
FrameRenderer::~FrameRenderer() = default;
Image FrameRenderer::render(const FrameScene& scene) { return impl_->render(scene); }
void FrameRenderer::clear() { impl_->clear(); }
void FrameRenderer::drawScene(const FrameScene& scene, const Camera& camera,
                              const PixelRect& where) {
  impl_->drawScene(scene, camera, where);
}
Image FrameRenderer::finish(const Marks& marks) { return impl_->finish(marks); }
int FrameRenderer::width() const { return impl_->width; }
int FrameRenderer::height() const { return impl_->height; }

}  // namespace granudamp

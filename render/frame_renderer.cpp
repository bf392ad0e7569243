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

Camera frameCamera(const FrameScene& s, ViewChoice view, int width, int height) {
  // The cavity fills the left 84% of the image; the right keeps the colour bar clear.
  constexpr float kUsed = 0.84f;
  const double pad = std::max(s.length, s.height) * 0.02;
  // The box over its motion range: padded along the drive's axis.
  Eigen::Vector3d low = Eigen::Vector3d::Zero(), high(s.length, s.height, s.width);
  low[s.driveAxis] += s.motionMin - pad;
  high[s.driveAxis] += s.motionMax + pad;
  Camera c = frameCavity(view, low, high,
                         kUsed * static_cast<double>(width) / static_cast<double>(height));
  Eigen::Matrix4f squeeze = Eigen::Matrix4f::Identity();
  squeeze(0, 0) = kUsed;
  squeeze(0, 3) = kUsed - 1.0f;  // x_clip' = kUsed x_clip - (1 - kUsed) w_clip
  c.projection = squeeze * c.projection;
  return c;
}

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
  std::vector<GlyphQuadVertex> overlay;

  Impl(int w, int h, ViewChoice v) : width(w), height(h), view(v) {
    MaskedFloatingPointTraps masked;
    createFramebuffers(w, h);
    sphereProgram = linkProgram(shaders::kSphereVertex, shaders::kSphereFragment);
    flatProgram = linkProgram(shaders::kFlatVertex, shaders::kFlatFragment);
    overlayProgram = linkProgram(shaders::kOverlayVertex, shaders::kOverlayFragment);
    createVertexArrays();
    text = std::make_unique<GlyphAtlas>(std::max(10, h / 30));
    smallText = std::make_unique<GlyphAtlas>(std::max(9, h / 40));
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

  // Vertical bar in the top-right corner, minimum at the bottom, with its range and label.
  void layoutColourBar(const ColourBar& colourBar, const std::array<float, 4>& ink,
                       std::vector<GlyphQuadVertex>& bar, std::vector<GlyphQuadVertex>& labels) {
    const float w = 0.025f * static_cast<float>(height), h = 0.3f * static_cast<float>(height);
    const float x0 = static_cast<float>(width) - 0.1f * static_cast<float>(height) - w;
    const float y0 = 0.08f * static_cast<float>(height);
    const int segments = 32;
    for (int k = 0; k < segments; ++k) {
      const float t0 = static_cast<float>(k) / static_cast<float>(segments);
      const float t1 = static_cast<float>(k + 1) / static_cast<float>(segments);
      const auto c0 = colourMap(t0), c1 = colourMap(t1);
      const float ya = y0 + h * (1 - t0), yb = y0 + h * (1 - t1);
      const GlyphQuadVertex a{x0, ya, c0[0], c0[1], c0[2], 1, 0, 0},
          b{x0 + w, ya, c0[0], c0[1], c0[2], 1, 0, 0}, cc{x0 + w, yb, c1[0], c1[1], c1[2], 1, 0, 0},
          d{x0, yb, c1[0], c1[1], c1[2], 1, 0, 0};
      bar.insert(bar.end(), {a, b, cc, a, cc, d});
    }
    const float labelX = x0 + w * 1.3f;
    const float line = static_cast<float>(smallText->lineHeight());
    smallText->layout(formatValue(colourBar.max, 3), labelX, y0 + 0.3f * line, ink, labels);
    smallText->layout(formatValue(colourBar.min, 3), labelX, y0 + h + 0.3f * line, ink, labels);
    const float labelWidth = smallText->width(colourBar.label);
    smallText->layout(colourBar.label,
                      static_cast<float>(width) - labelWidth - 0.02f * static_cast<float>(height),
                      y0 + h + 1.5f * line, ink, labels);
  }

  void drawOverlay(const FrameScene& s) {
    overlay.clear();
    const std::array<float, 4> ink{0.1f, 0.1f, 0.12f, 1.0f};
    float y = static_cast<float>(text->lineHeight()) * 1.1f;
    for (const std::string& line : s.lines) {
      text->layout(line, 0.02f * static_cast<float>(height), y, ink, overlay);
      y += static_cast<float>(text->lineHeight());
    }
    const std::size_t textVertices = overlay.size();
    std::vector<GlyphQuadVertex> bar;
    std::vector<GlyphQuadVertex> labels;
    if (s.colourBar.shown) layoutColourBar(s.colourBar, ink, bar, labels);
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
    const auto draw = [&](const std::vector<GlyphQuadVertex>& vertices, std::size_t first,
                          std::size_t count, bool withTexture, unsigned textureId) {
      if (count == 0) return;
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GlyphQuadVertex)),
                   vertices.data(), GL_STREAM_DRAW);
      glUniform1i(textured, withTexture ? 1 : 0);
      glBindTexture(GL_TEXTURE_2D, textureId);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(count));
    };
    draw(overlay, 0, textVertices, true, text->texture());
    draw(bar, 0, bar.size(), false, text->texture());
    draw(labels, 0, labels.size(), true, smallText->texture());
    glEnable(GL_DEPTH_TEST);
  }

  Image render(const FrameScene& s) {
    MaskedFloatingPointTraps masked;
    const Camera camera = frameCamera(s, view, width, height);
    const Eigen::Matrix4f viewProjection = camera.projection * camera.view;
    clearFrame();
    uploadCavity(s);
    drawBackWalls(s, viewProjection);
    if (s.count > 0) drawSpheres(s, camera);
    drawEdges(s, viewProjection);
    drawOverlay(s);
    return readBack();
  }

  void clearFrame() {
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
    : impl_(std::make_unique<Impl>(width, height, view)) {}
FrameRenderer::~FrameRenderer() = default;
Image FrameRenderer::render(const FrameScene& scene) { return impl_->render(scene); }
int FrameRenderer::width() const { return impl_->width; }
int FrameRenderer::height() const { return impl_->height; }

}  // namespace granudamp

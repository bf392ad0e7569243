// OSMesa backend of OffscreenContext. The context's own buffer is 1x1: every frame is drawn
// into framebuffer objects (OSMesa's buffer has no multisampling).
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <fenv.h>

#include <cstdlib>

#include "offscreen_context.hpp"

namespace granudamp {

MaskedFloatingPointTraps::MaskedFloatingPointTraps() : saved_(fegetexcept()) {
  fedisableexcept(FE_ALL_EXCEPT);
}
MaskedFloatingPointTraps::~MaskedFloatingPointTraps() {
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(saved_);
}

namespace {

class OSMesaOffscreenContext final : public OffscreenContext {
 public:
  OSMesaOffscreenContext() {
    MaskedFloatingPointTraps masked;
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) {
      throw RenderError(
          "cannot create an OSMesa OpenGL 3.3 core context (is libosmesa6 installed, and does "
          "its llvmpipe driver load?)");
    }
    if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaDestroyContext(context_);
      throw RenderError("cannot make the OSMesa context current");
    }
  }
  ~OSMesaOffscreenContext() override {
    MaskedFloatingPointTraps masked;
    OSMesaDestroyContext(context_);
  }
  std::string description() const override {
    const auto text = [](GLenum name) {
      const GLubyte* s = glGetString(name);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OpenGL " + text(GL_VERSION) + " on " + text(GL_RENDERER);
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char buffer_[4] = {};
};

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create() {
  const char* backend = std::getenv("GRANUDAMP_GL_BACKEND");
  if (backend && std::string(backend) != "osmesa") {
    throw RenderError("GRANUDAMP_GL_BACKEND=" + std::string(backend) +
                      ": no such OpenGL backend in this build (available: osmesa)");
  }
  return std::make_unique<OSMesaOffscreenContext>();
}

}  // namespace granudamp

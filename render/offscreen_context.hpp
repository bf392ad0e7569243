#pragma once
// A headless OpenGL 3.3+ core context. Creation sits behind this one interface so that the
// OSMesa backend (dropped by upstream Mesa in 25.1) can be replaced by EGL surfaceless.
#include <memory>
#include <stdexcept>
#include <string>

namespace granudamp {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OffscreenContext {
 public:
  // Makes the context current on this thread; throws RenderError when it cannot be created.
  // GRANUDAMP_GL_BACKEND picks the backend ("osmesa", the default and the only one built).
  static std::unique_ptr<OffscreenContext> create();
  virtual ~OffscreenContext() = default;
  virtual std::string description() const = 0;  // GL version and renderer
};

// Mesa's llvmpipe raises floating-point exceptions inside context creation and drawing;
// code that enables traps (the engine tests) must mask them around GL calls.
class MaskedFloatingPointTraps {
 public:
  MaskedFloatingPointTraps();
  ~MaskedFloatingPointTraps();
  MaskedFloatingPointTraps(const MaskedFloatingPointTraps&) = delete;
  MaskedFloatingPointTraps& operator=(const MaskedFloatingPointTraps&) = delete;

 private:
  int saved_;
};

}  // namespace granudamp

#pragma once
// A GLSL program from its two shaders' sources (shaders.hpp).

namespace granudamp {

// The linked program's GL name. Needs a current GL context; throws RenderError with the
// compiler's or the linker's log.
unsigned linkProgram(const char* vertexSource, const char* fragmentSource);

}  // namespace granudamp

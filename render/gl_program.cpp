#define GL_GLEXT_PROTOTYPES
#include "gl_program.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

#include "offscreen_context.hpp"

namespace granudamp {

namespace {

// Throws with the log of `object` (a shader or a program) unless its `status` is set.
void checkStatus(GLuint object, GLenum status, decltype(&glGetShaderiv) getParameter,
                 decltype(&glGetShaderInfoLog) getLog, const char* failed) {
  GLint ok = 0;
  getParameter(object, status, &ok);
  if (!ok) {
    char log[2048];
    getLog(object, sizeof log, nullptr, log);
    throw RenderError(std::string(failed) + log);
  }
}

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  checkStatus(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog,
              "shader compilation failed: ");
  return shader;
}

}  // namespace

unsigned linkProgram(const char* vertexSource, const char* fragmentSource) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertexSource),
               fs = compile(GL_FRAGMENT_SHADER, fragmentSource);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  checkStatus(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog,
              "shader link failed: ");
  return program;
}

}  // namespace granudamp

#include "render/gl/gl_program.h"

#include <string>

#include "core/error.h"
#include "render/shaders.h"

namespace gs::render {
namespace {

GLuint compile(const GladGLContext& gl, GLenum type, const char* source, const char* name) {
  const GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    throw RunError(std::string("render: ") + name + " does not compile: " + log);
  }
  return s;
}

}  // namespace

GLuint link_fullscreen_program(const GladGLContext& gl, const char* fragment_source,
                               const char* name) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, kFullscreenVert, "shaders/fullscreen.vert");
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source, name);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  const GLuint linked = gl.CreateProgram();
  gl.AttachShader(linked, vs);
  gl.AttachShader(linked, fs);
  gl.LinkProgram(linked);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(linked, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetProgramInfoLog(linked, sizeof log, nullptr, log);
    gl.DeleteProgram(linked);
    throw RunError(std::string("render: ") + name + " does not link: " + log);
  }
  return linked;
}

}  // namespace gs::render

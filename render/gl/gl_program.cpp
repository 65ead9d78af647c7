#include "render/gl/gl_program.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace gs::render {

GLuint link_program(const GladGLContext& gl, std::initializer_list<ShaderStage> stages) {
  const GLuint program = gl.CreateProgram();
  std::vector<GLuint> shaders;
  // Throws with the info log of `object` (a shader, or the program) when `status` is not set.
  auto check = [&](GLuint object, GLenum status, const std::string& what) {
    const bool shader = object != program;
    GLint ok = 0;
    (shader ? gl.GetShaderiv : gl.GetProgramiv)(object, status, &ok);
    if (ok) return;
    char log[4096] = {};
    (shader ? gl.GetShaderInfoLog : gl.GetProgramInfoLog)(object, sizeof log, nullptr, log);
    for (GLuint s : shaders) gl.DeleteShader(s);
    gl.DeleteProgram(program);
    throw RunError("render: " + what + ": " + log);
  };
  for (const ShaderStage& stage : stages) {
    const GLuint s = gl.CreateShader(stage.type);
    shaders.push_back(s);
    const std::vector<const char*> parts(stage.parts);
    gl.ShaderSource(s, GLsizei(parts.size()), parts.data(), nullptr);
    gl.CompileShader(s);
    check(s, GL_COMPILE_STATUS, std::string(stage.name) + " does not compile");
    gl.AttachShader(program, s);
  }
  gl.LinkProgram(program);
  check(program, GL_LINK_STATUS,
        std::string("the program of ") + stages.begin()->name + " does not link");
  for (GLuint s : shaders) gl.DeleteShader(s);  // the program keeps them while it lives
  return program;
}

}  // namespace gs::render

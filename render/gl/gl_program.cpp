#include "render/gl/gl_program.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace gs::render {

GLuint link_program(const GladGLContext& gl, std::initializer_list<ShaderStage> stages) {
  const GLuint program = gl.CreateProgram();
  std::vector<GLuint> shaders;
  auto fail = [&](const std::string& message) {
    for (GLuint s : shaders) gl.DeleteShader(s);
    gl.DeleteProgram(program);
    throw RunError("render: " + message);
  };
  for (const ShaderStage& stage : stages) {
    const GLuint s = gl.CreateShader(stage.type);
    shaders.push_back(s);
    const std::vector<const char*> parts(stage.parts);
    gl.ShaderSource(s, GLsizei(parts.size()), parts.data(), nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096] = {};
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      fail(std::string(stage.name) + " does not compile: " + log);
    }
    gl.AttachShader(program, s);
  }
  gl.LinkProgram(program);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    fail(std::string("the program of ") + stages.begin()->name + " does not link: " + log);
  }
  for (GLuint s : shaders) gl.DeleteShader(s);  // the program keeps them while it lives
  return program;
}

}  // namespace gs::render

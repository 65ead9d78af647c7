// Shader programs of the renderer, compiled and linked in the current context.
#pragma once

#include <glad/gl.h>

#include <initializer_list>

namespace gs::render {

// One shader stage; its source is the concatenation of `parts` (GL joins them), so shaders can
// share code without an include mechanism. `name` names it in errors.
struct ShaderStage {
  GLenum type;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
  std::initializer_list<const char*> parts;
  const char* name;
};

// Compiles the stages and links them into one program. Throws RunError with the GL info log when
// a stage does not compile or the program does not link; nothing it created is left behind then.
GLuint link_program(const GladGLContext& gl, std::initializer_list<ShaderStage> stages);

}  // namespace gs::render

// Shader programs of the renderer: the full-viewport triangle with one fragment shader.
#pragma once

#include <glad/gl.h>

namespace gs::render {

// Compiles and links `fragment_source` (named `name` in errors) with shaders/fullscreen.vert.
// Throws RunError with the GL info log when either does not compile or the program does not link.
GLuint link_fullscreen_program(const GladGLContext& gl, const char* fragment_source,
                               const char* name);

}  // namespace gs::render

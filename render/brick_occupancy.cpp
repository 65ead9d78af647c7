#include "render/brick_occupancy.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace gs::render {

std::array<int, 3> brick_counts(const int* dims, int shift) {
  const int edge = 1 << shift;
  return {(dims[0] + edge - 1) / edge, (dims[1] + edge - 1) / edge, (dims[2] + edge - 1) / edge};
}

BrickOccupancy::BrickOccupancy(const GladGLContext& gl, GLuint program, int resolution)
    : gl_(gl), program_(program) {
  while (((resolution - 1) >> shift_) + 1 > 64) ++shift_;
  gl_.GenFramebuffers(1, &fbo_);
  gl_.GenTextures(1, &texture_);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

void BrickOccupancy::destroy() {
  gl_.DeleteTextures(1, &texture_);
  gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteProgram(program_);
}

void BrickOccupancy::mark(GLuint vao, const int* dims, double iso) {
  const std::array<int, 3> n = brick_counts(dims, shift_);
  const int w = n[0], h = n[1] * n[2];
  gl_.ActiveTexture(GL_TEXTURE2);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  if (w > size_[0] || h > size_[1]) {
    size_[0] = std::max(w, size_[0]);
    size_[1] = std::max(h, size_[1]);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, size_[0], size_[1], 0, GL_RED, GL_UNSIGNED_BYTE,
                   nullptr);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RunError("render: R8 occupancy framebuffer of " + std::to_string(size_[0]) + " x " +
                     std::to_string(size_[1]) + " is incomplete");
  }
  gl_.UseProgram(program_);
  auto at = [&](const char* name) { return gl_.GetUniformLocation(program_, name); };
  gl_.Uniform1i(at("u_volume"), 0);
  gl_.Uniform3i(at("u_texels"), dims[0], dims[1], dims[2]);
  gl_.Uniform3i(at("u_bricks"), n[0], n[1], n[2]);
  gl_.Uniform1i(at("u_brick"), 1 << shift_);
  // Half the march's emission edge (iso/2): a margin no filtering or rounding can cross.
  gl_.Uniform1f(at("u_threshold"), float(0.25 * iso));
  gl_.Viewport(0, 0, w, h);
  gl_.BindVertexArray(vao);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace gs::render

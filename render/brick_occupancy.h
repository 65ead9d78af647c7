// The march's empty-brick skipping (docs/rendering.md, "Empty bricks are skipped"): per frame,
// render/shaders/occupancy.frag marks in a small R8 image the bricks of the volume that may show or
// glow; render/shaders/raymarch.frag jumps over the others.
#pragma once

#include <glad/gl.h>

#include <array>

namespace gs::render {

// Bricks of 2^shift texels along each axis of `dims` texels.
std::array<int, 3> brick_counts(const int* dims, int shift);

class BrickOccupancy {  // GL objects of one context, current in every call
 public:
  // `program`: occupancy.frag linked with the full-viewport triangle, owned from now on. Bricks
  // are 8^3 texels, larger for volumes above 512 texels: at most 64 bricks along an axis.
  BrickOccupancy(const GladGLContext& gl, GLuint program, int resolution);
  void destroy();  // deletes the GL objects

  // Marks the bricks of the volume in texture unit 0 (`dims` texels) where some texel reaches
  // iso/4 and binds the image to texture unit 2; leaves its own framebuffer bound. Throws RunError
  // when the image's framebuffer is incomplete.
  void mark(GLuint vao, const int* dims, double iso);
  int shift() const { return shift_; }  // [-] log2 of the brick edge in texels

 private:
  const GladGLContext& gl_;
  GLuint program_ = 0, fbo_ = 0, texture_ = 0;
  int size_[2] = {0, 0};  // [bricks] allocated width, height of the image
  int shift_ = 3;
};

}  // namespace gs::render

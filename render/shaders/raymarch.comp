// The march as a compute shader (GL 4.3): one invocation per pixel, written to the frame's RGBA8
// image. Compute work runs on every multiprocessor of a GPU; fragments run only on those with
// graphics units, which on an H100 are few.
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba8) writeonly uniform image2D u_target;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, ivec2(u_viewport)))) return;
  imageStore(u_target, pixel, march_pixel(vec2(pixel) + 0.5));
}

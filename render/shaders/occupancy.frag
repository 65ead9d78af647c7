#version 330 core
// Which bricks of u_brick^3 texels the ray-marcher (raymarch.frag) may skip: one fragment per brick,
// 1 where some texel of the brick grown by one texel on every side (the footprint of every
// trilinear sample inside the brick) reaches u_threshold, else 0. A skipped sample then reads below
// u_threshold < iso/2: it neither glows nor crosses the surface, so skipping it changes nothing.
// Bricks lie in a 2D image: x = brick x, y = brick y + brick z * bricks along y.

uniform sampler3D u_volume;  // r: density [-]
uniform ivec3 u_texels;      // [texels] of u_volume
uniform ivec3 u_bricks;      // [bricks] along each axis
uniform int u_brick;         // [texels] brick edge
uniform float u_threshold;   // [-] density

out vec4 occupied;

void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  ivec3 b = ivec3(f.x, f.y % u_bricks.y, f.y / u_bricks.y);
  // Clamped as CLAMP_TO_EDGE clamps the samples' texels.
  ivec3 lo = max(b * u_brick - 1, ivec3(0));
  ivec3 hi = min(b * u_brick + u_brick, u_texels - 1);
  float reached = 0.0;
  for (int z = lo.z; z <= hi.z && reached == 0.0; ++z)
    for (int y = lo.y; y <= hi.y && reached == 0.0; ++y)
      for (int x = lo.x; x <= hi.x; ++x)
        if (texelFetch(u_volume, ivec3(x, y, z), 0).r >= u_threshold) {
          reached = 1.0;
          break;
        }
  occupied = vec4(reached, 0.0, 0.0, 1.0);
}

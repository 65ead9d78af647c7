#include "render/march_uniforms.h"

#include <array>
#include <cmath>

#include "core/error.h"
#include "render/glow_cie1931.h"
#include "render/glow_planck.h"

namespace gs::render {
namespace {

double srgb_decode(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

struct Basis {
  Vec3d forward, right, up;
};

Basis camera_basis(const CameraKeyframe& c, const Vec3d& up) {
  const Vec3d f = c.target - c.position;
  if (!(length(f) > 0)) throw InputError("camera: position and target coincide");
  Basis b;
  b.forward = f * (1.0 / length(f));
  const Vec3d r = cross(b.forward, up);
  if (!(length(r) > 1e-9 * length(up)))
    throw InputError("camera: view direction is parallel to up");
  b.right = r * (1.0 / length(r));
  b.up = cross(b.right, b.forward);
  return b;
}

// Uniforms of one program, by name.
struct Uniforms {
  const GladGLContext& gl;
  GLuint program;
  void set(const char* name, double v) const {
    gl.Uniform1f(gl.GetUniformLocation(program, name), float(v));
  }
  void set(const char* name, int v) const { gl.Uniform1i(gl.GetUniformLocation(program, name), v); }
  void set(const char* name, double x, double y) const {
    gl.Uniform2f(gl.GetUniformLocation(program, name), float(x), float(y));
  }
  void set(const char* name, double x, double y, double z) const {
    gl.Uniform3f(gl.GetUniformLocation(program, name), float(x), float(y), float(z));
  }
  void set(const char* name, const Vec3d& v) const { set(name, v.x, v.y, v.z); }
  void set(const char* name, const std::array<double, 3>& v) const { set(name, v[0], v[1], v[2]); }
};

}  // namespace

void set_march_uniforms(const GladGLContext& gl, GLuint program, const MarchFrame& f) {
  const RenderSpec& spec = f.spec;
  const VolumeGrid& g = f.grid;
  const VoxelBox& active = f.active;
  const int* dims = f.dims;
  const CameraKeyframe& camera = f.camera;
  const CameraSpec& lens = f.lens;
  const LightKeyframe& light = f.light;
  const LightSpec& light_spec = f.light_spec;
  const bool glow = f.glow;
  const Uniforms u{gl, program};
  const Basis b = camera_basis(camera, lens.up);
  const double step = spec.step * g.voxel;  // [m]
  const Vec3d size{dims[0] * double(g.voxel), dims[1] * double(g.voxel), dims[2] * double(g.voxel)};
  gl.UseProgram(program);
  u.set("u_volume", 0);
  u.set("u_glow_table", 1);
  u.set("u_box_min", g.origin[0], g.origin[1], g.origin[2]);
  u.set("u_box_size", size);
  // Empty active box: a zero-size box at the origin corner that no ray enters.
  Vec3d lo{g.origin[0], g.origin[1], g.origin[2]}, hi = lo;
  if (!active.empty()) {
    lo = {g.origin[0] + active.lo[0] * double(g.voxel),
          g.origin[1] + active.lo[1] * double(g.voxel),
          g.origin[2] + active.lo[2] * double(g.voxel)};
    hi = {g.origin[0] + (active.hi[0] + 1) * double(g.voxel),
          g.origin[1] + (active.hi[1] + 1) * double(g.voxel),
          g.origin[2] + (active.hi[2] + 1) * double(g.voxel)};
  }
  u.set("u_march_min", lo);
  u.set("u_march_max", hi);
  u.set("u_voxel", g.voxel, g.voxel, g.voxel);
  u.set("u_viewport", spec.width, spec.height);
  u.set("u_eye", camera.position);
  u.set("u_right", b.right);
  u.set("u_up", b.up);
  u.set("u_forward", b.forward);
  u.set("u_tan_half_fov", std::tan(0.5 * lens.fov_deg * kPi / 180.0));
  u.set("u_light_pos", light.position);
  u.set("u_light_color", light_spec.color);
  u.set("u_ambient", light_spec.ambient);
  u.set("u_glass_color", spec.glass_color);
  u.set("u_specular", spec.specular);
  u.set("u_shininess", spec.shininess);
  u.set("u_background", srgb_decode(spec.background[0]), srgb_decode(spec.background[1]),
        srgb_decode(spec.background[2]));
  u.set("u_iso", spec.iso);
  u.set("u_step", step);
  u.set("u_max_steps", static_cast<int>(std::ceil(length(size) / step)) + 2);
  const int mode = !glow || spec.glow == GlowMode::kOff ? 0
                   : spec.glow == GlowMode::kThesis     ? 1
                                                        : 2;
  u.set("u_glow_mode", mode);
  ThesisGlowChannel c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = thesis_glow_channel(spec.wavelengths_nm[i] * 1e-9, spec.thesis_q);
  u.set("u_thesis_a", c[0].a, c[1].a, c[2].a);
  u.set("u_thesis_b", c[0].b, c[1].b, c[2].b);
  // thesis: the thesis's per-voxel sum whatever the step; cie: emission per path length.
  u.set("u_glow_weight", mode == 1 ? spec.step : spec.exposure * step / kGlowReferencePath);
  u.set("u_glow_range", kGlowTableMinCelsius, kGlowTableMaxCelsius);
  u.set("u_glow_texels", double(kGlowTableEntries));
  u.set("u_target", 0);  // the compute march's image unit (no such uniform in the fragment march)
}

}  // namespace gs::render

#include "render/renderer.h"

#include <glad/gl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.h"
#include "render/device_volume.h"
#include "render/glow_cie1931.h"
#include "render/glow_planck.h"
#include "render/shaders.h"
#include "render/volume_builder.h"

namespace gs::render {
namespace {

constexpr int kGlowTableEntries = 512;

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

double srgb_decode(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

void check_spec(const RenderSpec& s) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("render." + what);
  };
  need(s.width >= 1 && s.height >= 1, "width/height: must be >= 1 px, got " +
                                          std::to_string(s.width) + " x " +
                                          std::to_string(s.height));
  need(s.volume_resolution >= 2,
       "volume_resolution: must be >= 2, got " + std::to_string(s.volume_resolution));
  need(s.step > 0, "step: must be > 0 voxels, got " + std::to_string(s.step));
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

}  // namespace

struct FrameRenderer::Impl {
  RenderSpec spec;
  std::unique_ptr<GlContext> context;
  GladGLContext gl{};
  GLuint program = 0, vao = 0, fbo = 0, color = 0, glow_texture = 0, march_query = 0;
  // The host volume's texture, sized to each grid, and a DeviceVolume's: resolution^3, allocated
  // once, registered with CUDA (a registered texture must not be re-specified).
  GLuint volume_texture = 0, device_texture = 0;
  int texture_dims[3] = {0, 0, 0};
  int device_resolution = 0;
  long long device_texture_id = 0;  // process-unique id of device_texture's storage
  Volume volume;
  VoxelBox active;  // where the density reaches iso/2: the only voxels that show or glow
  std::vector<std::uint8_t> pixels;  // [-] RGBA8 (height * width * 4), GL order: row 0 = bottom
  RenderTimings timings;
  std::string renderer;

  void check_gl(const char* where) {
    const GLenum e = gl.GetError();
    if (e != GL_NO_ERROR) {
      char code[16];
      std::snprintf(code, sizeof code, "0x%04X", e);
      throw RunError(std::string("render: GL error ") + code + " in " + where + " (" +
                     context->provider() + ")");
    }
  }

  GLuint compile(GLenum type, const char* source, const char* name) {
    const GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &source, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[4096] = {};
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw RunError(std::string("render: ") + name + " does not compile: " + log);
    }
    return s;
  }

  void build_program() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kFullscreenVert, "shaders/fullscreen.vert");
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kRaymarchFrag, "shaders/raymarch.frag");
    program = gl.CreateProgram();
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    gl.LinkProgram(program);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[4096] = {};
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw RunError(std::string("render: ray-march program does not link: ") + log);
    }
  }

  void build_targets() {
    gl.GenVertexArrays(1, &vao);  // core profile draws need a vertex array, even an empty one
    gl.GenQueries(1, &march_query);
    gl.GenRenderbuffers(1, &color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, spec.width, spec.height);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RunError("render: RGBA8 framebuffer of " + std::to_string(spec.width) + " x " +
                     std::to_string(spec.height) + " is incomplete");
    for (GLuint* texture : {&volume_texture, &device_texture}) {
      gl.GenTextures(1, texture);
      gl.BindTexture(GL_TEXTURE_3D, *texture);
      gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        gl.TexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    }
    const std::vector<float> table = cie_glow_table(kGlowTableEntries);
    gl.GenTextures(1, &glow_texture);
    gl.BindTexture(GL_TEXTURE_1D, glow_texture);
    gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexImage1D(GL_TEXTURE_1D, 0, GL_RGB32F, kGlowTableEntries, 0, GL_RGB, GL_FLOAT,
                  table.data());
    pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * 4);
  }

  // Sizes the host volume's texture to the grid and fills it.
  void upload_volume() {
    const VolumeGrid& g = volume.grid;
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_3D, volume_texture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (texture_dims[0] == g.nx && texture_dims[1] == g.ny && texture_dims[2] == g.nz) {
      gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, g.nx, g.ny, g.nz, GL_RG, GL_FLOAT,
                       volume.texels.data());
    } else {
      gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RG32F, g.nx, g.ny, g.nz, 0, GL_RG, GL_FLOAT,
                    volume.texels.data());
      texture_dims[0] = g.nx;
      texture_dims[1] = g.ny;
      texture_dims[2] = g.nz;
    }
  }

  // The device texture at resolution^3 texels (re-specified only when the resolution changes).
  void size_device_texture(int resolution) {
    static std::atomic<long long> textures_made{0};
    if (device_resolution == resolution) return;
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_3D, device_texture);
    gl.TexImage3D(GL_TEXTURE_3D, 0, GL_RG32F, resolution, resolution, resolution, 0, GL_RG,
                  GL_FLOAT, nullptr);
    device_resolution = resolution;
    device_texture_id = ++textures_made;
  }

  // March and read back, from the volume texture as it stands.
  Image draw(GLuint texture, const int* dims, const CameraKeyframe& camera, const CameraSpec& lens,
             const LightKeyframe& light, const LightSpec& light_spec, bool glow) {
    auto t = std::chrono::steady_clock::now();
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_3D, texture);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_1D, glow_texture);
    set_uniforms(dims, camera, lens, light, light_spec, glow);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.Viewport(0, 0, spec.width, spec.height);
    gl.BindVertexArray(vao);
    gl.BeginQuery(GL_TIME_ELAPSED, march_query);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.EndQuery(GL_TIME_ELAPSED);
    gl.Finish();
    timings.march_ms = elapsed_ms(t);
    GLuint64 march_ns = 0;  // available: the draw has finished
    gl.GetQueryObjectui64v(march_query, GL_QUERY_RESULT, &march_ns);
    timings.march_gpu_ms = 1e-6 * double(march_ns);

    t = std::chrono::steady_clock::now();
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, spec.width, spec.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    check_gl("render");
    Image image{spec.width, spec.height, std::vector<std::uint8_t>(pixels.size())};
    const std::size_t row = static_cast<std::size_t>(spec.width) * 4;
    for (int y = 0; y < spec.height; ++y)  // GL's row 0 is the bottom, the image's is the top
      std::memcpy(image.rgba.data() + y * row, pixels.data() + (spec.height - 1 - y) * row, row);
    timings.readback_ms = elapsed_ms(t);
    return image;
  }

  void set(const char* name, double v) {
    gl.Uniform1f(gl.GetUniformLocation(program, name), float(v));
  }
  void set(const char* name, int v) { gl.Uniform1i(gl.GetUniformLocation(program, name), v); }
  void set(const char* name, double x, double y) {
    gl.Uniform2f(gl.GetUniformLocation(program, name), float(x), float(y));
  }
  void set(const char* name, double x, double y, double z) {
    gl.Uniform3f(gl.GetUniformLocation(program, name), float(x), float(y), float(z));
  }
  void set(const char* name, const Vec3d& v) { set(name, v.x, v.y, v.z); }
  void set(const char* name, const std::array<double, 3>& v) { set(name, v[0], v[1], v[2]); }

  // `dims`: texels of the sampled texture, which a GPU volume fills only from its corner.
  void set_uniforms(const int* dims, const CameraKeyframe& camera, const CameraSpec& lens,
                    const LightKeyframe& light, const LightSpec& light_spec, bool glow) {
    const VolumeGrid& g = volume.grid;
    const Basis b = camera_basis(camera, lens.up);
    const double step = spec.step * g.voxel;  // [m]
    const Vec3d size{dims[0] * double(g.voxel), dims[1] * double(g.voxel),
                     dims[2] * double(g.voxel)};
    gl.UseProgram(program);
    set("u_volume", 0);
    set("u_glow_table", 1);
    set("u_box_min", g.origin[0], g.origin[1], g.origin[2]);
    set("u_box_size", size);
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
    set("u_march_min", lo);
    set("u_march_max", hi);
    set("u_voxel", g.voxel, g.voxel, g.voxel);
    set("u_viewport", spec.width, spec.height);
    set("u_eye", camera.position);
    set("u_right", b.right);
    set("u_up", b.up);
    set("u_forward", b.forward);
    set("u_tan_half_fov", std::tan(0.5 * lens.fov_deg * kPi / 180.0));
    set("u_light_pos", light.position);
    set("u_light_color", light_spec.color);
    set("u_ambient", light_spec.ambient);
    set("u_glass_color", spec.glass_color);
    set("u_specular", spec.specular);
    set("u_shininess", spec.shininess);
    set("u_background", srgb_decode(spec.background[0]), srgb_decode(spec.background[1]),
        srgb_decode(spec.background[2]));
    set("u_iso", spec.iso);
    set("u_step", step);
    set("u_max_steps", static_cast<int>(std::ceil(length(size) / step)) + 2);
    const int mode = !glow || spec.glow == GlowMode::kOff ? 0
                     : spec.glow == GlowMode::kThesis     ? 1
                                                          : 2;
    set("u_glow_mode", mode);
    ThesisGlowChannel c[3];
    for (int i = 0; i < 3; ++i)
      c[i] = thesis_glow_channel(spec.wavelengths_nm[i] * 1e-9, spec.thesis_q);
    set("u_thesis_a", c[0].a, c[1].a, c[2].a);
    set("u_thesis_b", c[0].b, c[1].b, c[2].b);
    // thesis: the thesis's per-voxel sum whatever the step; cie: emission per path length.
    set("u_glow_weight", mode == 1 ? spec.step : spec.exposure * step / kGlowReferencePath);
    set("u_glow_range", kGlowTableMinCelsius, kGlowTableMaxCelsius);
    set("u_glow_texels", double(kGlowTableEntries));
  }
};

FrameRenderer::FrameRenderer(const RenderSpec& spec) : FrameRenderer(spec, nullptr) {}

FrameRenderer::FrameRenderer(const RenderSpec& spec, std::unique_ptr<GlContext> context)
    : impl_(std::make_unique<Impl>()) {
  check_spec(spec);
  impl_->spec = spec;
  impl_->context = context ? std::move(context) : create_gl_context(effective_gl_choice(spec.gl));
  Impl& m = *impl_;
  m.context->make_current();
  const int version = gladLoadGLContextUserPtr(
      &m.gl,
      [](void* ctx, const char* name) -> GLADapiproc {
        return reinterpret_cast<GLADapiproc>(static_cast<GlContext*>(ctx)->proc_address(name));
      },
      m.context.get());
  if (version == 0)
    throw RunError("render: cannot load GL entry points (" + m.context->provider() + ")");
  const char* version_text = reinterpret_cast<const char*>(m.gl.GetString(GL_VERSION));
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw RunError("render: OpenGL 3.3 core needed, " + m.context->provider() + " gives " +
                   (version_text ? version_text : "no version"));
  m.renderer = reinterpret_cast<const char*>(m.gl.GetString(GL_RENDERER));
  m.build_program();
  m.build_targets();
  m.check_gl("set-up");
}

FrameRenderer::~FrameRenderer() {
  Impl& m = *impl_;
  try {
    m.context->make_current();
  } catch (const RunError&) {
    return;  // the context is gone, and its objects with it
  }
  m.gl.DeleteTextures(1, &m.volume_texture);
  m.gl.DeleteTextures(1, &m.device_texture);
  m.gl.DeleteTextures(1, &m.glow_texture);
  m.gl.DeleteFramebuffers(1, &m.fbo);
  m.gl.DeleteRenderbuffers(1, &m.color);
  m.gl.DeleteVertexArrays(1, &m.vao);
  m.gl.DeleteQueries(1, &m.march_query);
  m.gl.DeleteProgram(m.program);
}

Image FrameRenderer::render(const ParticlesView& particles, const CameraKeyframe& camera,
                            const CameraSpec& lens, const LightKeyframe& light,
                            const LightSpec& light_spec) {
  Impl& m = *impl_;
  m.context->make_current();
  auto t = std::chrono::steady_clock::now();
  build_volume(particles, m.spec.volume_resolution, m.volume);
  m.timings.splat_phases_ms.clear();
  m.active = active_box(m.volume, float(0.5 * m.spec.iso));
  m.timings.splat_ms = elapsed_ms(t);

  t = std::chrono::steady_clock::now();
  m.upload_volume();
  m.gl.Finish();
  m.timings.upload_ms = elapsed_ms(t);
  return m.draw(m.volume_texture, m.texture_dims, camera, lens, light, light_spec,
                particles.temperature != nullptr);
}

Image FrameRenderer::render(DeviceVolume& volume, const CameraKeyframe& camera,
                            const CameraSpec& lens, const LightKeyframe& light,
                            const LightSpec& light_spec) {
  Impl& m = *impl_;
  m.context->make_current();
  auto t = std::chrono::steady_clock::now();
  const int r = m.spec.volume_resolution;
  m.size_device_texture(r);
  m.check_gl("volume texture");
  volume.build(m.device_texture, m.device_texture_id, r, float(0.5 * m.spec.iso), m.volume.grid,
               m.active);
  m.timings.splat_ms = elapsed_ms(t);
  m.timings.splat_phases_ms = volume.last_phases();
  m.timings.upload_ms = 0;  // the splat writes the texture in place
  const int dims[3] = {r, r, r};
  return m.draw(m.device_texture, dims, camera, lens, light, light_spec, true);
}

RenderTimings FrameRenderer::last_timings() const {
  return impl_->timings;
}
std::string FrameRenderer::gl_renderer() const {
  return impl_->renderer;
}
std::string FrameRenderer::gl_provider() const {
  return impl_->context->provider();
}

}  // namespace gs::render

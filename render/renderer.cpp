#include "render/renderer.h"

#include <glad/gl.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <utility>

#include "core/error.h"
#include "render/device_volume.h"
#include "render/gl/gl_program.h"
#include "render/glow_cie1931.h"
#include "render/march_uniforms.h"
#include "render/shaders.h"
#include "render/volume_builder.h"

namespace gs::render {
namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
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

}  // namespace

struct FrameRenderer::Impl {
  RenderSpec spec;
  std::unique_ptr<GlContext> context;
  GladGLContext gl{};
  // The march as a fragment shader and, where the context has GL 4.3, as a compute shader, which
  // frames use then (march_shader).
  GLuint fragment_program = 0, compute_program = 0;
  MarchShader march_shader = MarchShader::kFragment;
  GLuint vao = 0, fbo = 0, color = 0, glow_texture = 0, march_query = 0;
  // submit()'s two slots, used in turn: each a pixel buffer its frame is read back into and the
  // timer query of its march.
  GLuint pack_buffers[2] = {0, 0}, slot_queries[2] = {0, 0};
  int pending = -1;  // slot of the frame submitted last and not yet returned, or -1
  // The host volume's texture, sized to each grid, and a DeviceVolume's: resolution^3, allocated
  // once, registered with CUDA (a registered texture must not be re-specified).
  GLuint volume_texture = 0, device_texture = 0;
  int texture_dims[3] = {0, 0, 0};
  GLenum host_format = GL_RG32F, texture_format = 0;  // wanted and current of volume_texture
  int device_resolution = 0;
  long long device_texture_id = 0;  // process-unique id of device_texture's storage
  Volume volume;
  VoxelBox active;  // where the density reaches iso/2: the only voxels that show or glow
  std::vector<std::uint8_t> pixels;  // [-] RGBA8 (height * width * 4), GL order: row 0 = bottom
  RenderTimings timings;
  std::string renderer;  // GL_RENDERER
  std::string version;   // GL_VERSION

  void check_gl(const char* where) {
    const GLenum e = gl.GetError();
    if (e != GL_NO_ERROR) {
      char code[16];
      std::snprintf(code, sizeof code, "0x%04X", e);
      throw RunError(std::string("render: GL error ") + code + " in " + where + " (" +
                     context->provider() + ")");
    }
  }

  void build_programs() {
    fragment_program =
        link_program(gl, {{GL_VERTEX_SHADER, {kFullscreenVert}, "shaders/fullscreen.vert"},
                          {GL_FRAGMENT_SHADER,
                           {"#version 330 core\n", kRaymarchGlsl, kRaymarchFrag},
                           "shaders/raymarch.glsl + raymarch.frag"}});
    if (gl.VERSION_4_3) {
      compute_program = link_program(gl, {{GL_COMPUTE_SHADER,
                                           {"#version 430 core\n", kRaymarchGlsl, kRaymarchComp},
                                           "shaders/raymarch.glsl + raymarch.comp"}});
      march_shader = MarchShader::kCompute;
    }
  }

  void build_targets() {
    gl.GenVertexArrays(1, &vao);  // core profile draws need a vertex array, even an empty one
    gl.GenQueries(1, &march_query);
    gl.GenQueries(2, slot_queries);
    gl.GenBuffers(2, pack_buffers);
    for (GLuint buffer : pack_buffers) {
      gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
      gl.BufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(spec.width) * spec.height * 4, nullptr,
                    GL_STREAM_READ);
    }
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    // The frame: a texture, so that the fragment march draws into it as the framebuffer's colour
    // and the compute march stores into it as an image; read back from the framebuffer either way.
    gl.GenTextures(1, &color);
    gl.BindTexture(GL_TEXTURE_2D, color);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, spec.width, spec.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  nullptr);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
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
    if (texture_dims[0] == g.nx && texture_dims[1] == g.ny && texture_dims[2] == g.nz &&
        texture_format == host_format) {
      gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, g.nx, g.ny, g.nz, GL_RG, GL_FLOAT,
                       volume.texels.data());
    } else {
      gl.TexImage3D(GL_TEXTURE_3D, 0, GLint(host_format), g.nx, g.ny, g.nz, 0, GL_RG, GL_FLOAT,
                    volume.texels.data());
      texture_format = host_format;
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

  // The host volume: fit, splat, upload; `wait` times the upload to completion.
  void splat_and_upload(const ParticlesView& particles, bool wait) {
    auto t = std::chrono::steady_clock::now();
    build_volume(particles, spec.volume_resolution, volume);
    timings.splat_phases_ms.clear();
    active = active_box(volume, float(0.5 * spec.iso));
    timings.splat_ms = elapsed_ms(t);
    t = std::chrono::steady_clock::now();
    upload_volume();
    if (wait) gl.Finish();
    timings.upload_ms = elapsed_ms(t);
  }

  // A DeviceVolume splats into the device texture; returns the texture's dims.
  std::array<int, 3> build_device(DeviceVolume& device) {
    auto t = std::chrono::steady_clock::now();
    const int r = spec.volume_resolution;
    size_device_texture(r);
    check_gl("volume texture");
    device.build(device_texture, device_texture_id, r, float(0.5 * spec.iso), volume.grid, active);
    timings.splat_ms = elapsed_ms(t);
    timings.splat_phases_ms = device.last_phases();
    timings.upload_ms = 0;  // the splat writes the texture in place
    return {r, r, r};
  }

  // Everything up to the march's draw or dispatch, from the volume texture as it stands; leaves
  // the frame's framebuffer bound for the read-back.
  void issue_march(GLuint texture, const int* dims, const CameraKeyframe& camera,
                   const CameraSpec& lens, const LightKeyframe& light, const LightSpec& light_spec,
                   bool glow, GLuint query) {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_3D, texture);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_1D, glow_texture);
    const bool compute = march_shader == MarchShader::kCompute;
    set_march_uniforms(gl, compute ? compute_program : fragment_program,
                       {spec, volume.grid, active, dims, camera, lens, light, light_spec, glow});
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.BeginQuery(GL_TIME_ELAPSED, query);
    if (compute) {
      gl.BindImageTexture(0, color, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
      gl.DispatchCompute(GLuint(spec.width + 7) / 8, GLuint(spec.height + 7) / 8, 1);
      // The image's stores become visible to the read-back through the framebuffer.
      gl.MemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    } else {
      gl.Viewport(0, 0, spec.width, spec.height);
      gl.BindVertexArray(vao);
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    gl.EndQuery(GL_TIME_ELAPSED);
  }

  // GL's rows (row 0 the bottom) as an image (row 0 the top).
  Image flipped(const std::uint8_t* gl_rows) const {
    Image image{spec.width, spec.height, std::vector<std::uint8_t>(pixels.size())};
    const std::size_t row = static_cast<std::size_t>(spec.width) * 4;
    for (int y = 0; y < spec.height; ++y)
      std::memcpy(image.rgba.data() + y * row, gl_rows + (spec.height - 1 - y) * row, row);
    return image;
  }

  double query_ms(GLuint query) {  // waits for the query's result
    GLuint64 ns = 0;
    gl.GetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
    return 1e-6 * double(ns);
  }

  void refuse_while_pending() const {
    if (pending >= 0)
      throw RunError("render: render() while a submitted frame is pending (finish() it first)");
  }

  // March and read back, waiting for each.
  Image draw(GLuint texture, const int* dims, const CameraKeyframe& camera, const CameraSpec& lens,
             const LightKeyframe& light, const LightSpec& light_spec, bool glow) {
    auto t = std::chrono::steady_clock::now();
    issue_march(texture, dims, camera, lens, light, light_spec, glow, march_query);
    gl.Finish();
    timings.march_ms = elapsed_ms(t);
    timings.march_gpu_ms = query_ms(march_query);

    t = std::chrono::steady_clock::now();
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, spec.width, spec.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    check_gl("render");
    Image image = flipped(pixels.data());
    timings.readback_ms = elapsed_ms(t);
    return image;
  }

  // Issues the march and its read-back into the free slot's pixel buffer without waiting, then
  // returns the frame pending before it.
  std::optional<Image> pipeline(GLuint texture, const int* dims, const CameraKeyframe& camera,
                                const CameraSpec& lens, const LightKeyframe& light,
                                const LightSpec& light_spec, bool glow) {
    const int slot = pending == 0 ? 1 : 0;
    const auto t = std::chrono::steady_clock::now();
    issue_march(texture, dims, camera, lens, light, light_spec, glow, slot_queries[slot]);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, pack_buffers[slot]);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, spec.width, spec.height, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.Flush();  // the GPU starts now, not when the driver's command buffer fills
    check_gl("render");
    timings.march_ms = elapsed_ms(t);
    timings.march_gpu_ms = timings.readback_ms = 0;
    const int previous = std::exchange(pending, -1);
    std::optional<Image> image;
    if (previous >= 0) image = collect(previous);
    pending = slot;
    return image;
  }

  // The frame of `slot`, from its pixel buffer (waits for its read-back).
  Image collect(int slot) {
    const auto t = std::chrono::steady_clock::now();
    const GLsizeiptr size = GLsizeiptr(pixels.size());
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, pack_buffers[slot]);
    const void* mapped = gl.MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, size, GL_MAP_READ_BIT);
    if (mapped == nullptr) {
      gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
      check_gl("read-back map");
      throw RunError("render: cannot map the read-back buffer (" + context->provider() + ")");
    }
    Image image = flipped(static_cast<const std::uint8_t*>(mapped));
    const bool intact = gl.UnmapBuffer(GL_PIXEL_PACK_BUFFER) == GL_TRUE;
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    check_gl("read-back");
    if (!intact)  // GL says the buffer's contents were lost while mapped
      throw RunError("render: the read-back buffer was corrupted while mapped (" +
                     context->provider() + ")");
    timings.readback_ms = elapsed_ms(t);
    timings.march_gpu_ms = query_ms(slot_queries[slot]);
    return image;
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
  m.version = version_text ? version_text : "no version";
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw RunError("render: OpenGL 3.3 core needed, " + m.context->provider() + " gives " +
                   m.version);
  m.renderer = reinterpret_cast<const char*>(m.gl.GetString(GL_RENDERER));
  m.build_programs();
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
  m.gl.DeleteTextures(1, &m.color);
  m.gl.DeleteVertexArrays(1, &m.vao);
  m.gl.DeleteQueries(1, &m.march_query);
  m.gl.DeleteQueries(2, m.slot_queries);
  m.gl.DeleteBuffers(2, m.pack_buffers);
  m.gl.DeleteProgram(m.fragment_program);
  m.gl.DeleteProgram(m.compute_program);
}

Image FrameRenderer::render(const ParticlesView& particles, const CameraKeyframe& camera,
                            const CameraSpec& lens, const LightKeyframe& light,
                            const LightSpec& light_spec) {
  Impl& m = *impl_;
  m.refuse_while_pending();
  m.context->make_current();
  m.splat_and_upload(particles, true);
  return m.draw(m.volume_texture, m.texture_dims, camera, lens, light, light_spec,
                particles.temperature != nullptr);
}

Image FrameRenderer::render(DeviceVolume& volume, const CameraKeyframe& camera,
                            const CameraSpec& lens, const LightKeyframe& light,
                            const LightSpec& light_spec) {
  Impl& m = *impl_;
  m.refuse_while_pending();
  m.context->make_current();
  const std::array<int, 3> dims = m.build_device(volume);
  return m.draw(m.device_texture, dims.data(), camera, lens, light, light_spec, true);
}

std::optional<Image> FrameRenderer::submit(const ParticlesView& particles,
                                           const CameraKeyframe& camera, const CameraSpec& lens,
                                           const LightKeyframe& light,
                                           const LightSpec& light_spec) {
  Impl& m = *impl_;
  m.context->make_current();
  m.splat_and_upload(particles, false);
  return m.pipeline(m.volume_texture, m.texture_dims, camera, lens, light, light_spec,
                    particles.temperature != nullptr);
}

std::optional<Image> FrameRenderer::submit(DeviceVolume& volume, const CameraKeyframe& camera,
                                           const CameraSpec& lens, const LightKeyframe& light,
                                           const LightSpec& light_spec) {
  Impl& m = *impl_;
  m.context->make_current();
  const std::array<int, 3> dims = m.build_device(volume);
  return m.pipeline(m.device_texture, dims.data(), camera, lens, light, light_spec, true);
}

std::optional<Image> FrameRenderer::finish() {
  Impl& m = *impl_;
  const int previous = std::exchange(m.pending, -1);
  if (previous < 0) return std::nullopt;
  m.context->make_current();
  return m.collect(previous);
}

void FrameRenderer::set_half_float_host_volume(bool half) {
  impl_->host_format = half ? GL_RG16F : GL_RG32F;
}

MarchShader FrameRenderer::march_shader() const {
  return impl_->march_shader;
}

const char* FrameRenderer::march_shader_name() const {
  return impl_->march_shader == MarchShader::kCompute ? "compute" : "fragment";
}

void FrameRenderer::set_march_shader(MarchShader shader) {
  if (shader == MarchShader::kCompute && impl_->compute_program == 0)
    throw RunError("render: a compute march needs OpenGL 4.3, " + impl_->context->provider() +
                   " gives " + impl_->version);
  impl_->march_shader = shader;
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

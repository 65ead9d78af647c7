// Offscreen frames of the glass: particles -> density and temperature volumes (splat_volume.h) ->
// one ray-marching shader (compute where the context has GL 4.3, else fragment) in a headless GL
// >= 3.3 core context -> 8-bit RGBA in memory.
// docs/rendering.md describes the look, the glow modes, the GL providers and the golden tests.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/render_spec.h"
#include "render/gl/gl_context.h"

namespace gs::render {

struct Image {
  int width = 0, height = 0;       // [px]
  std::vector<std::uint8_t> rgba;  // [-] sRGB (height * width * 4), row 0 = top
};

// The particle state to draw, borrowed for one render() call. The app converts gs::Snapshot's
// "position" and "temperature" fields (f32 or f64) to these float arrays.
struct ParticlesView {
  int count = 0;
  const float* position = nullptr;     // [m] (count * 3) xyz interleaved
  const float* temperature = nullptr;  // [degC] (count), or null: no glow
  double support_radius = 0;           // [m] h, the splat radius
  double spacing = 0;                  // [m] rest lattice spacing: density 1 = glass at rest
};

// Wall times are the host's. A render() waits for each phase; a submit() waits for nothing but the
// splat, so its upload and march are the time to issue them, and its march_gpu_ms and readback_ms
// belong to the frame it returns (0 when it returns none).
struct RenderTimings {
  double splat_ms = 0;      // [ms] fit the grid, splat, normalise (CPU; on the GPU for a
                            // DeviceVolume, its copy into the texture included)
  double upload_ms = 0;     // [ms] volume -> 3D texture (host upload; 0 for a DeviceVolume)
  double march_ms = 0;      // [ms] the ray-march draw or dispatch, to completion (glFinish)
  double march_gpu_ms = 0;  // [ms] of it, the GPU's own time (GL timer query)
  double readback_ms = 0;   // [ms] glReadPixels (submit: mapping the pixel buffer) and the row flip
  // A DeviceVolume's phases of splat_ms (its last_phases()): GPU time between CUDA events, and
  // the host's wall time for issuing and waiting.
  std::vector<std::pair<std::string, double>> splat_phases_ms;
};

class DeviceVolume;

// Which shader of the march draws the frames; both give the same pixels.
enum class MarchShader { kFragment, kCompute };

class FrameRenderer {  // owns its GL context; not thread-safe; create once per run
 public:
  // Creates the context named by spec.gl (refined by env GLASSSIM_GL when auto); throws RunError
  // naming the provider tried and why it failed, InputError for a bad GLASSSIM_GL value.
  explicit FrameRenderer(const RenderSpec& spec);
  // For tests and benchmarks that pick the exact provider (e.g. EGL Mesa surfaceless for goldens).
  FrameRenderer(const RenderSpec& spec, std::unique_ptr<GlContext> context);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // camera and light are already interpolated to the frame's time (camera_at, light_at).
  Image render(const ParticlesView& particles, const CameraKeyframe& camera, const CameraSpec& lens,
               const LightKeyframe& light, const LightSpec& light_spec);

  // The same from a volume the GPU builds from device-resident particles (device_volume.h).
  Image render(DeviceVolume& volume, const CameraKeyframe& camera, const CameraSpec& lens,
               const LightKeyframe& light, const LightSpec& light_spec);

  // Pipelined frames, byte for byte those of render(): submit() issues a frame without waiting for
  // the GL (its pixels go to a pixel-buffer object) and returns the frame submitted before it;
  // finish() returns the last one. A frame whose submit() throws is never returned, nor is one
  // pending when a later submit() fails to read its predecessor. render() between them throws.
  std::optional<Image> submit(const ParticlesView& particles, const CameraKeyframe& camera,
                              const CameraSpec& lens, const LightKeyframe& light,
                              const LightSpec& light_spec);
  std::optional<Image> submit(DeviceVolume& volume, const CameraKeyframe& camera,
                              const CameraSpec& lens, const LightKeyframe& light,
                              const LightSpec& light_spec);
  std::optional<Image> finish();

  // The host volume's texture format from the next frame on: RG32F (what frames use), or RG16F for
  // the benchmark's measure of what half floats would save in the march.
  void set_half_float_host_volume(bool half);
  // The march's shader: compute when the context has GL 4.3 (GPUs run compute on all their
  // multiprocessors, fragments only on those with graphics units), else fragment. Setting it is
  // for the benchmark's and the tests' comparison; kCompute without GL 4.3 throws RunError.
  MarchShader march_shader() const;
  void set_march_shader(MarchShader shader);
  const char* march_shader_name() const;  // "compute" or "fragment"

  RenderTimings last_timings() const;
  std::string gl_renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_provider() const;  // "egl device 0", "egl surfaceless", "osmesa"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Keyframe interpolation: linear between the two keyframes around t (keyframes in ascending time),
// held constant before the first and after the last.
CameraKeyframe camera_at(const CameraSpec& spec, double t);
LightKeyframe light_at(const LightSpec& spec, double t);

}  // namespace gs::render

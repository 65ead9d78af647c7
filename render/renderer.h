// Offscreen frames of the glass: particles -> density and temperature volumes (splat_volume.h) ->
// one ray-marching fragment shader in a headless GL 3.3 core context -> 8-bit RGBA in memory.
// docs/rendering.md describes the look, the glow modes, the GL providers and the golden tests.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/scenario.h"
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

struct RenderTimings {
  double splat_ms = 0;      // [ms] fit the grid, splat, normalise (CPU; on the GPU for a
                            // DeviceVolume, its copy into the texture included)
  double upload_ms = 0;     // [ms] volume -> 3D texture (host upload; 0 for a DeviceVolume)
  double march_ms = 0;      // [ms] the ray-march draw, to completion (glFinish)
  double march_gpu_ms = 0;  // [ms] of it, the GPU's own time for the draw (GL timer query)
  double readback_ms = 0;   // [ms] glReadPixels and the row flip
  // A DeviceVolume's phases of splat_ms, GPU time between CUDA events (its last_phases()).
  std::vector<std::pair<std::string, double>> splat_phases_ms;
};

class DeviceVolume;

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

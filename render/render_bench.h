// `glasssim bench --render`: milliseconds per frame, split into splat / upload / march / readback,
// for a fixed synthetic body (16^3 particles at 1 mm, hot at the top) from the default camera.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/render_spec.h"
#include "render/renderer.h"

namespace gs::render {

struct RenderBenchResult {
  int width = 0, height = 0;  // [px]
  int volume_resolution = 0;  // [voxels] along the longest side
  int frames = 0;             // [-] timed frames (after one warm-up frame)
  std::string provider, gl_renderer;
  std::string source;  // what was drawn and where it was splatted
  double splat_ms = 0, upload_ms = 0, march_ms = 0, readback_ms = 0;  // [ms] mean per frame
  double march_gpu_ms = 0;                                            // [ms] GPU time of the draw
  std::vector<std::pair<std::string, double>> splat_phases;           // [ms] a GPU volume's, mean
  double total_ms() const { return splat_ms + upload_ms + march_ms + readback_ms; }
  // The same frames pipelined (FrameRenderer::submit), back to back, `between` before each.
  std::string between;      // what runs between pipelined frames, or empty
  double pipelined_ms = 0;  // [ms] wall time per frame, `between` and the final finish() included
  RenderTimings pipelined;  // [ms] their mean timings (phases: splat_phases above are render()'s)
  // render() again from an RG16F host volume: what half floats would save in the march.
  bool half_float_compared = false;
  double half_march_ms = 0, half_march_gpu_ms = 0;  // [ms] mean per frame
  std::string march_shader;  // the renderer's, which frames above use: "compute" or "fragment"
  // render() again with the fragment march, where frames use the compute one: what compute saves.
  bool fragment_compared = false;
  double fragment_march_ms = 0, fragment_march_gpu_ms = 0;  // [ms] mean per frame
};

// Draws one frame with the renderer it is given (which holds the size and settings): render()
// when `pipelined` is false, else submit().
using BenchFrame = std::function<std::optional<Image>(FrameRenderer&, bool pipelined)>;

// Work between pipelined frames, e.g. a simulation step as `run` does with frame_every = 1.
struct BenchBetween {
  std::string label;
  std::function<void()> run;
};

// Renders 256^2 and 512^2 frames from a 128^3 volume with `base`'s settings otherwise (its gl
// choice included), `frames` times each after one warm-up frame, each frame drawn by `draw`; then
// `frames` pipelined frames, each after `between` when it is set; then, where the frames use the
// compute march, `frames` with the fragment one and, with `compare_half_float` (host volumes only),
// `frames` from an RG16F texture.
std::vector<RenderBenchResult> bench_render(const RenderSpec& base, int frames,
                                            const BenchFrame& draw, const std::string& source,
                                            const BenchBetween& between = {},
                                            bool compare_half_float = false);
// The same for the synthetic 16^3 body splatted on the CPU, with the RG16F comparison.
std::vector<RenderBenchResult> bench_render(const RenderSpec& base, int frames);

// One line per result, for the CLI: "256x256 from 128^3: 12.3 ms/frame (splat ... ) on ...".
std::string format_bench(const std::vector<RenderBenchResult>& results);

}  // namespace gs::render

#include "render/render_bench.h"

#include <cstdio>

#include "render/renderer.h"
#include "render/synthetic_body.h"

namespace gs::render {

std::vector<RenderBenchResult> bench_render(const RenderSpec& base, int frames) {
  const SyntheticBody body = lattice_body(16, 1e-3, {0, 0, 0.02}, 900.0, 1500.0);
  const CameraSpec lens;
  const LightSpec light;
  return bench_render(
      base, frames,
      [&](FrameRenderer& renderer) {
        return renderer.render(body.view(), camera_at(lens, 0), lens, light_at(light, 0), light);
      },
      "16^3 lattice, CPU splat");
}

std::vector<RenderBenchResult> bench_render(const RenderSpec& base, int frames,
                                            const BenchFrame& draw, const std::string& source) {
  std::vector<RenderBenchResult> results;
  for (int size : {256, 512}) {
    RenderSpec spec = base;
    spec.width = spec.height = size;
    spec.volume_resolution = 128;
    FrameRenderer renderer(spec);
    RenderBenchResult r;
    r.width = r.height = size;
    r.volume_resolution = spec.volume_resolution;
    r.frames = frames;
    r.provider = renderer.gl_provider();
    r.gl_renderer = renderer.gl_renderer();
    r.source = source;
    draw(renderer);
    for (int f = 0; f < frames; ++f) {
      draw(renderer);
      const RenderTimings t = renderer.last_timings();
      r.splat_ms += t.splat_ms / frames;
      r.upload_ms += t.upload_ms / frames;
      r.march_ms += t.march_ms / frames;
      r.readback_ms += t.readback_ms / frames;
      r.march_gpu_ms += t.march_gpu_ms / frames;
      r.splat_phases.resize(t.splat_phases_ms.size());
      for (std::size_t p = 0; p < t.splat_phases_ms.size(); ++p) {
        r.splat_phases[p].first = t.splat_phases_ms[p].first;
        r.splat_phases[p].second += t.splat_phases_ms[p].second / frames;
      }
    }
    results.push_back(r);
  }
  return results;
}

std::string format_bench(const std::vector<RenderBenchResult>& results) {
  std::string out;
  for (const RenderBenchResult& r : results) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "render %dx%d from %d^3: %.3f ms/frame (splat %.3f, upload %.3f, march %.3f, "
                  "readback %.3f; %d frames of %s) on %s, %s\n",
                  r.width, r.height, r.volume_resolution, r.total_ms(), r.splat_ms, r.upload_ms,
                  r.march_ms, r.readback_ms, r.frames, r.source.c_str(), r.provider.c_str(),
                  r.gl_renderer.c_str());
    out += line;
    std::snprintf(line, sizeof line, "  march by GL timer query %.3f ms", r.march_gpu_ms);
    out += line;
    if (!r.splat_phases.empty()) out += "; splat on the GPU:";
    for (const auto& [name, ms] : r.splat_phases) {
      std::snprintf(line, sizeof line, " %s %.3f", name.c_str(), ms);
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace gs::render

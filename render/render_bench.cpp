#include "render/render_bench.h"

#include <chrono>
#include <cstdio>

#include "render/renderer.h"
#include "render/synthetic_body.h"

namespace gs::render {

namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

// Adds `t / frames` to `sum`, phase by phase.
void accumulate(RenderTimings& sum, const RenderTimings& t, int frames) {
  sum.splat_ms += t.splat_ms / frames;
  sum.upload_ms += t.upload_ms / frames;
  sum.march_ms += t.march_ms / frames;
  sum.readback_ms += t.readback_ms / frames;
  sum.march_gpu_ms += t.march_gpu_ms / frames;
  sum.splat_phases_ms.resize(t.splat_phases_ms.size());
  for (std::size_t p = 0; p < t.splat_phases_ms.size(); ++p) {
    sum.splat_phases_ms[p].first = t.splat_phases_ms[p].first;
    sum.splat_phases_ms[p].second += t.splat_phases_ms[p].second / frames;
  }
}

}  // namespace

std::vector<RenderBenchResult> bench_render(const RenderSpec& base, int frames) {
  const SyntheticBody body = lattice_body(16, 1e-3, {0, 0, 0.02}, 900.0, 1500.0);
  const CameraSpec lens;
  const LightSpec light;
  return bench_render(
      base, frames,
      [&](FrameRenderer& renderer, bool pipelined) -> std::optional<Image> {
        const CameraKeyframe camera = camera_at(lens, 0);
        const LightKeyframe lamp = light_at(light, 0);
        if (pipelined) return renderer.submit(body.view(), camera, lens, lamp, light);
        return renderer.render(body.view(), camera, lens, lamp, light);
      },
      "16^3 lattice, CPU splat", {}, true);
}

std::vector<RenderBenchResult> bench_render(const RenderSpec& base, int frames,
                                            const BenchFrame& draw, const std::string& source,
                                            const BenchBetween& between, bool compare_half_float) {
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
    r.between = between.label;
    draw(renderer, false);
    RenderTimings sum;
    for (int f = 0; f < frames; ++f) {
      draw(renderer, false);
      accumulate(sum, renderer.last_timings(), frames);
    }
    r.splat_ms = sum.splat_ms;
    r.upload_ms = sum.upload_ms;
    r.march_ms = sum.march_ms;
    r.readback_ms = sum.readback_ms;
    r.march_gpu_ms = sum.march_gpu_ms;
    r.splat_phases = sum.splat_phases_ms;

    // Pipelined: frame f's march time and read-back are reported when frame f + 1 is submitted.
    const auto t = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) {
      if (between.run) between.run();
      draw(renderer, true);
      accumulate(r.pipelined, renderer.last_timings(), frames);
    }
    renderer.finish();
    r.pipelined_ms = elapsed_ms(t) / frames;
    const RenderTimings last = renderer.last_timings();
    r.pipelined.readback_ms += last.readback_ms / frames;
    r.pipelined.march_gpu_ms += last.march_gpu_ms / frames;

    // Mean march wall and GPU time over `frames` frames after a warm-up one.
    auto mean_march = [&](double& wall_ms, double& gpu_ms) {
      draw(renderer, false);
      for (int f = 0; f < frames; ++f) {
        draw(renderer, false);
        wall_ms += renderer.last_timings().march_ms / frames;
        gpu_ms += renderer.last_timings().march_gpu_ms / frames;
      }
    };
    r.march_shader = renderer.march_shader_name();
    if (renderer.march_shader() == MarchShader::kCompute) {
      renderer.set_march_shader(MarchShader::kFragment);
      mean_march(r.fragment_march_ms, r.fragment_march_gpu_ms);
      renderer.set_march_shader(MarchShader::kCompute);
      r.fragment_compared = true;
    }

    if (compare_half_float) {
      renderer.set_half_float_host_volume(true);
      mean_march(r.half_march_ms, r.half_march_gpu_ms);
      renderer.set_half_float_host_volume(false);
      r.half_float_compared = true;
    }
    results.push_back(r);
  }
  return results;
}

std::string format_bench(const std::vector<RenderBenchResult>& results) {
  std::string out;
  char line[512];
  auto phases = [&](const std::vector<std::pair<std::string, double>>& list) {
    for (const auto& [name, ms] : list) {
      std::snprintf(line, sizeof line, " %s %.3f", name.c_str(), ms);
      out += line;
    }
  };
  for (const RenderBenchResult& r : results) {
    std::snprintf(line, sizeof line,
                  "render %dx%d from %d^3: %.3f ms/frame (splat %.3f, upload %.3f, march %.3f, "
                  "readback %.3f; %d frames of %s, %s march) on %s, %s\n",
                  r.width, r.height, r.volume_resolution, r.total_ms(), r.splat_ms, r.upload_ms,
                  r.march_ms, r.readback_ms, r.frames, r.source.c_str(), r.march_shader.c_str(),
                  r.provider.c_str(), r.gl_renderer.c_str());
    out += line;
    std::snprintf(line, sizeof line, "  march by GL timer query %.3f ms", r.march_gpu_ms);
    out += line;
    if (!r.splat_phases.empty()) out += "; splat phases [ms]:";
    phases(r.splat_phases);
    const RenderTimings& p = r.pipelined;
    std::snprintf(line, sizeof line,
                  "\n  pipelined%s%s: %.3f ms/frame wall (splat %.3f, upload issue %.3f, march "
                  "issue %.3f, read-back map %.3f; march by GL timer query %.3f)",
                  r.between.empty() ? "" : ", before each frame ", r.between.c_str(),
                  r.pipelined_ms, p.splat_ms, p.upload_ms, p.march_ms, p.readback_ms,
                  p.march_gpu_ms);
    out += line;
    if (!p.splat_phases_ms.empty()) out += "; splat phases [ms]:";
    phases(p.splat_phases_ms);
    out += "\n";
    if (r.fragment_compared) {
      std::snprintf(line, sizeof line,
                    "  march by the fragment shader instead (same frames): %.3f, by GL timer query "
                    "%.3f\n",
                    r.fragment_march_ms, r.fragment_march_gpu_ms);
      out += line;
    }
    if (r.half_float_compared) {
      std::snprintf(line, sizeof line,
                    "  from an RG16F volume instead (frames use RG32F): march %.3f, by GL timer "
                    "query %.3f\n",
                    r.half_march_ms, r.half_march_gpu_ms);
      out += line;
    }
  }
  return out;
}

}  // namespace gs::render

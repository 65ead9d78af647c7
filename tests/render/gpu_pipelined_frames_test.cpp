// Pipelined frames of a GPU volume (FrameRenderer::submit with render/cuda/cuda_volume.h), the path
// `glasssim run` takes on CUDA with the NVIDIA EGL device: byte for byte the frames render() draws
// of the same states, in order. Label gpu; skipped, visibly, without a CUDA device and
// /dev/nvidia0.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/cuda/cuda_backend.h"
#include "backends/backends.h"
#include "core/tool_path.h"
#include "golden_file.h"
#include "io/scenario_yaml.h"
#include "render/cuda/cuda_volume.h"
#include "render/gl/gl_context.h"
#include "render/renderer.h"

namespace gs::render {
namespace {

TEST(GpuPipelinedFrames, DeviceVolumeFramesAreTheRenderedOnesInOrder) {
  if (cuda::device_name().empty()) GTEST_SKIP() << "no CUDA device";
  if (!std::filesystem::exists("/dev/nvidia0")) GTEST_SKIP() << "no NVIDIA device (/dev/nvidia0)";
  Scenario s = load_scenario((testing::golden_dir() / "golden-scene.yaml").string());
  s.solver.backend = BackendKind::kCuda;
  std::unique_ptr<Simulation> sim = make_simulation(s);
  const double h = s.body.spacing * s.physics.smoothing_length_ratio;
  // One volume per renderer: each registers its own renderer's texture once.
  FrameRenderer direct(s.render, create_egl_context(EglTarget::kDevice));
  FrameRenderer pipelined(s.render, create_egl_context(EglTarget::kDevice));
  std::unique_ptr<DeviceVolume> direct_volume =
      make_cuda_volume(*sim, h, s.body.spacing, s.body.temperature);
  std::unique_ptr<DeviceVolume> pipelined_volume =
      make_cuda_volume(*sim, h, s.body.spacing, s.body.temperature);

  std::vector<Image> expected, got;
  for (const long long frame_step : {400LL, 410LL, 1000LL, 1600LL}) {
    while (sim->step_index() < frame_step)
      sim->step(evaluate_tool_paths(s.tools, s.heat_passes, sim->time() + s.solver.dt));
    const CameraKeyframe camera = camera_at(s.camera, sim->time());
    const LightKeyframe light = light_at(s.light, sim->time());
    expected.push_back(direct.render(*direct_volume, camera, s.camera, light, s.light));
    std::optional<Image> previous =
        pipelined.submit(*pipelined_volume, camera, s.camera, light, s.light);
    EXPECT_EQ(previous.has_value(), expected.size() > 1) << "step " << frame_step;
    if (previous) got.push_back(std::move(*previous));
  }
  std::optional<Image> last = pipelined.finish();
  ASSERT_TRUE(last.has_value());
  got.push_back(std::move(*last));
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t f = 0; f < got.size(); ++f) {
    if (f > 0) {
      EXPECT_NE(expected[f].rgba, expected[f - 1].rgba) << "frames " << f - 1 << ", " << f;
    }
    EXPECT_EQ(got[f].rgba, expected[f].rgba) << "frame " << f << " differs from render()'s";
  }
  EXPECT_GT(pipelined.last_timings().march_gpu_ms, 0.0);
}

}  // namespace
}  // namespace gs::render

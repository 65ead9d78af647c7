// The GPU volume (render/cuda/cuda_volume.h) against the host's (render/volume_builder.h), and
// CUDA frames against the goldens. Needs a CUDA device and the NVIDIA EGL device (CUDA-GL interop):
// label gpu, skipped visibly elsewhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../render/frame_compare.h"
#include "../render/golden_file.h"
#include "backends/backends.h"
#include "core/error.h"
#include "core/tool_path.h"
#include "cuda_test_support.h"
#include "io/scenario_yaml.h"
#include "render/cuda/cuda_volume.h"
#include "render/gl/gl_context.h"
#include "render/renderer.h"
#include "render/snapshot_particles.h"
#include "render/volume_builder.h"

namespace gs {
namespace {

namespace fs = std::filesystem;
using render::testing::compare_frames;

#define GS_REQUIRE_NVIDIA_EGL()                                                              \
  do {                                                                                       \
    GS_REQUIRE_CUDA_DEVICE();                                                                \
    if (!fs::exists("/dev/nvidia0")) GTEST_SKIP() << "no NVIDIA device node (/dev/nvidia0)"; \
  } while (false)

// The pulled bench scene after 300 steps: hot, moving, gripped.
struct PulledBody {
  Scene scene = bench_scene(16);
  std::unique_ptr<Simulation> sim = test::run_scene(scene, BackendKind::kCuda, 300);
  double h() const { return scene.setup.body.spacing * scene.setup.physics.smoothing_length_ratio; }
  double spacing() const { return scene.setup.body.spacing; }
};

// Same grid, same active box; texels equal up to float summation order (the GPU sums each voxel's
// particles by bin, the CPU by particle): density within 1e-5 of its range [0, ~1.2], temperature
// within 0.05 degC wherever a particle reaches the voxel with weight.
TEST(CudaVolume, EqualsTheHostVolume) {
  GS_REQUIRE_NVIDIA_EGL();
  PulledBody body;
  const Snapshot snapshot = body.sim->snapshot();
  render::SnapshotParticles copy;
  render::Volume host;
  const int resolution = 96;
  render::build_volume(copy.view(snapshot, body.h(), body.spacing(), 0.0), resolution, host);
  const render::VoxelBox host_active = render::active_box(host, 0.25f);

  std::unique_ptr<render::DeviceVolume> gpu =
      render::make_cuda_volume(*body.sim, body.h(), body.spacing(), 0.0);
  render::VolumeGrid grid;
  render::VoxelBox active;
  gpu->build(0, 0, resolution, 0.25f, grid, active);
  EXPECT_EQ(grid.nx, host.grid.nx);
  EXPECT_EQ(grid.ny, host.grid.ny);
  EXPECT_EQ(grid.nz, host.grid.nz);
  EXPECT_EQ(grid.voxel, host.grid.voxel);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(grid.origin[a], host.grid.origin[a]) << "axis " << a;
    // A voxel whose density sits at the threshold may go either way with the summation order.
    EXPECT_NEAR(active.lo[a], host_active.lo[a], 1) << "axis " << a;
    EXPECT_NEAR(active.hi[a], host_active.hi[a], 1) << "axis " << a;
  }
  const std::vector<float> texels = gpu->download_texels();
  ASSERT_EQ(texels.size(), host.texels.size());
  double max_density = 0, max_temperature = 0, density_sum_gpu = 0, density_sum_cpu = 0;
  for (std::size_t v = 0; v < texels.size() / 2; ++v) {
    max_density = std::max(max_density, double(std::abs(texels[2 * v] - host.texels[2 * v])));
    if (host.temperature_weight[v] > 1e-3f)
      max_temperature =
          std::max(max_temperature, double(std::abs(texels[2 * v + 1] - host.texels[2 * v + 1])));
    density_sum_gpu += texels[2 * v];
    density_sum_cpu += host.texels[2 * v];
  }
  RecordProperty("max_density_difference", std::to_string(max_density));
  RecordProperty("max_temperature_difference", std::to_string(max_temperature));
  EXPECT_LE(max_density, 1e-5);
  EXPECT_LE(max_temperature, 0.05);
  EXPECT_NEAR(density_sum_gpu, density_sum_cpu, 1e-6 * density_sum_cpu);
  EXPECT_GT(density_sum_gpu, 0);
}

// Two builds of one state give the same texels bit for bit: each voxel sums in (bin, id) order.
TEST(CudaVolume, IsDeterministic) {
  GS_REQUIRE_NVIDIA_EGL();
  PulledBody body;
  std::unique_ptr<render::DeviceVolume> gpu =
      render::make_cuda_volume(*body.sim, body.h(), body.spacing(), 0.0);
  render::VolumeGrid grid;
  render::VoxelBox active;
  gpu->build(0, 0, 64, 0.25f, grid, active);
  const std::vector<float> first = gpu->download_texels();
  gpu->build(0, 0, 64, 0.25f, grid, active);
  EXPECT_EQ(first, gpu->download_texels());
}

// Without heat and VFT viscosity (which reads temperatures) the state has no temperatures: the
// volume glows at the given uniform temperature, as the host path glows at the body's.
TEST(CudaVolume, HeatOffGlowsAtTheUniformTemperature) {
  GS_REQUIRE_NVIDIA_EGL();
  Scene scene = bench_scene(16);
  scene.setup.physics.heat = false;
  scene.setup.physics.viscosity = false;
  const std::unique_ptr<Simulation> sim = test::run_scene(scene, BackendKind::kCuda, 10);
  ASSERT_EQ(sim->device_state().temperature, nullptr);
  const double h = scene.setup.body.spacing * scene.setup.physics.smoothing_length_ratio;
  std::unique_ptr<render::DeviceVolume> gpu =
      render::make_cuda_volume(*sim, h, scene.setup.body.spacing, 1234.0);
  render::VolumeGrid grid;
  render::VoxelBox active;
  gpu->build(0, 0, 64, 0.25f, grid, active);
  const std::vector<float> texels = gpu->download_texels();
  int inside = 0;
  for (std::size_t v = 0; v < texels.size() / 2; ++v) {
    if (texels[2 * v] < 0.5f) continue;
    ++inside;
    EXPECT_NEAR(texels[2 * v + 1], 1234.0f, 1e-3f) << "voxel " << v;
  }
  EXPECT_GT(inside, 1000);
}

TEST(CudaVolume, NamesANonFiniteParticle) {
  GS_REQUIRE_NVIDIA_EGL();
  PulledBody body;
  Snapshot snapshot = body.sim->snapshot();
  SnapshotField* position = nullptr;
  for (SnapshotField& f : snapshot.fields)
    if (f.name == "position") position = &f;
  ASSERT_NE(position, nullptr);
  if (!position->f32.empty())
    position->f32[3 * 77 + 1] = NAN;
  else
    position->f64[3 * 77 + 1] = NAN;
  body.sim->restore(snapshot);
  std::unique_ptr<render::DeviceVolume> gpu =
      render::make_cuda_volume(*body.sim, body.h(), body.spacing(), 0.0);
  render::VolumeGrid grid;
  render::VoxelBox active;
  try {
    gpu->build(0, 0, 64, 0.25f, grid, active);
    FAIL() << "no error for a NaN position";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(), "render: particle 77 has a non-finite position");
  }
}

// The golden scene simulated on CUDA and splatted on the GPU, drawn by the NVIDIA EGL device,
// passes the llvmpipe goldens by the golden metric (the CUDA state is within 1e-3 spacings of the
// CPU's: docs/cuda.md), and equals the host-splatted frame of the same state.
TEST(CudaVolume, GoldenSceneOnTheGpuMatchesTheGoldens) {
  GS_REQUIRE_NVIDIA_EGL();
  if (render::testing::updating_goldens()) GTEST_SKIP() << "goldens come from Mesa llvmpipe only";
  Scenario s = load_scenario((render::testing::golden_dir() / "golden-scene.yaml").string());
  s.solver.backend = BackendKind::kCuda;
  std::unique_ptr<Simulation> sim = make_simulation(s);
  render::FrameRenderer renderer(s.render, render::create_egl_context(render::EglTarget::kDevice));
  const double h = s.body.spacing * s.physics.smoothing_length_ratio;
  std::unique_ptr<render::DeviceVolume> gpu =
      render::make_cuda_volume(*sim, h, s.body.spacing, s.body.temperature);
  for (const long long frame_step : {400LL, 1000LL, 1600LL}) {
    while (sim->step_index() < frame_step)
      sim->step(evaluate_tool_paths(s.tools, s.heat_passes, sim->time() + s.solver.dt));
    const CameraKeyframe camera = render::camera_at(s.camera, sim->time());
    const LightKeyframe light = render::light_at(s.light, sim->time());
    const render::Image frame = renderer.render(*gpu, camera, s.camera, light, s.light);
    const std::string name = "golden_scene_step" + std::to_string(frame_step);
    render::testing::check_golden(name, name + ".cuda", frame, renderer);

    const Snapshot snapshot = sim->snapshot();
    render::SnapshotParticles copy;
    const render::Image host =
        renderer.render(copy.view(snapshot, h, s.body.spacing, s.body.temperature), camera,
                        s.camera, light, s.light);
    const render::testing::FrameDiff diff = compare_frames(frame.rgba, host.rgba);
    EXPECT_LE(diff.max_error, 2) << name << ": " << diff.describe();
  }
}

}  // namespace
}  // namespace gs

// Golden frames of a real scene (label `golden`): tests/golden/golden-scene.yaml, a small
// pull-spike, simulated with the CPU backend through the library path the app takes
// (load_scenario, make_simulation, one step per evaluate_tool_paths at the step's end time, as
// app/run_loop.cpp does), its snapshots converted to float as app/render_frame.cpp does, drawn by
// Mesa's llvmpipe (EGL surfaceless) and compared with tests/golden/golden_scene_step<N>.png by the
// metric of frame_compare.h. The CPU backend is bit-identical for any thread count, so the states
// are the same on every x86-64 host. GpuGoldenScene draws the same states through the NVIDIA EGL
// device against the same goldens; it is skipped, visibly, where there is none.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "backends/backends.h"
#include "core/error.h"
#include "core/tool_path.h"
#include "frame_compare.h"
#include "golden_file.h"
#include "io/scenario_yaml.h"
#include "render/snapshot_particles.h"

namespace gs::render {
namespace {

namespace fs = std::filesystem;

// Before the grip (cooling under the flame), mid-pull, end of the scene.
constexpr std::array<long long, 3> kFrameSteps = {400, 1000, 1600};

struct SceneRun {
  Scenario scenario;
  std::vector<Snapshot> snapshots;  // at kFrameSteps
  std::vector<StepStats> stats;     // at kFrameSteps
};

// Simulated once per process: every test here draws or checks the same states.
const SceneRun& golden_scene_run() {
  static const SceneRun run = [] {
    SceneRun r;
    r.scenario = load_scenario((testing::golden_dir() / "golden-scene.yaml").string());
    const Scenario& s = r.scenario;
    std::unique_ptr<Simulation> sim = make_simulation(s);
    for (const long long frame_step : kFrameSteps) {
      while (sim->step_index() < frame_step)
        sim->step(evaluate_tool_paths(s.tools, s.heat_passes, sim->time() + s.solver.dt));
      r.snapshots.push_back(sim->snapshot());
      r.stats.push_back(sim->stats());
    }
    return r;
  }();
  return run;
}

std::string frame_name(long long step) {
  return "golden_scene_step" + std::to_string(step);
}

// The frame app/render_frame.cpp makes of this snapshot, through the given renderer.
Image render_snapshot(FrameRenderer& renderer, const Scenario& s, const Snapshot& snapshot) {
  SnapshotParticles particles;
  const ParticlesView view =
      particles.view(snapshot, s.body.spacing * s.physics.smoothing_length_ratio, s.body.spacing,
                     s.body.temperature);
  return renderer.render(view, camera_at(s.camera, snapshot.time), s.camera,
                         light_at(s.light, snapshot.time), s.light);
}

// Highest particle [m]: where the top of the glass is.
double top_z(const Snapshot& snapshot) {
  SnapshotParticles particles;
  const ParticlesView view = particles.view(snapshot, 1, 1, 0);
  double top = view.position[2];
  for (int i = 0; i < view.count; ++i) top = std::max(top, double(view.position[3 * i + 2]));
  return top;
}

// The goldens show what the scene claims: the skin cools below the 1000 degC start while the flame
// heats the top above it, nothing is gripped before 0.01 s, and the gripped top then rises with the
// tweezers (at least 3 of their 4 mm by the last frame).
TEST(GoldenScene, CoolsHeatsGripsAndPulls) {
  const SceneRun& run = golden_scene_run();
  const StepStats& before = run.stats[0];
  EXPECT_LT(before.min_temperature, 990.0);
  EXPECT_GT(run.stats[2].max_temperature, 1010.0);
  EXPECT_EQ(before.gripped, 0);
  EXPECT_GT(run.stats[1].gripped, 0);
  EXPECT_GT(run.stats[2].gripped, 0);
  const double top_before = top_z(run.snapshots[0]), top_end = top_z(run.snapshots[2]);
  RecordProperty("min_temperature_step400", std::to_string(before.min_temperature));
  RecordProperty("max_temperature_step1600", std::to_string(run.stats[2].max_temperature));
  RecordProperty("gripped_step1600", run.stats[2].gripped);
  RecordProperty("top_z_step400", std::to_string(top_before));
  RecordProperty("top_z_step1600", std::to_string(top_end));
  EXPECT_GT(top_end, top_before + 3e-3) << "top " << top_before << " m -> " << top_end << " m";
}

TEST(GoldenScene, MesaEglMatchesTheGoldens) {
  const SceneRun& run = golden_scene_run();
  FrameRenderer renderer(run.scenario.render, create_egl_context(EglTarget::kMesaSurfaceless));
  std::vector<Image> frames;
  for (std::size_t f = 0; f < kFrameSteps.size(); ++f) {
    frames.push_back(render_snapshot(renderer, run.scenario, run.snapshots[f]));
    const std::string name = frame_name(kFrameSteps[f]);
    testing::check_golden(name, name, frames.back(), renderer);
  }
  // Each golden pins a different state: consecutive frames fail the metric against each other.
  for (std::size_t f = 1; f < frames.size(); ++f)
    EXPECT_FALSE(testing::compare_frames(frames[f].rgba, frames[f - 1].rgba).matches())
        << frame_name(kFrameSteps[f]) << " looks like " << frame_name(kFrameSteps[f - 1]);
}

// Run on GPU hosts (label gpu): the NVIDIA EGL device must pass the llvmpipe goldens by
// the same metric; docs/rendering.md says when a separate NVIDIA golden would be used instead.
TEST(GpuGoldenScene, NvidiaEglDeviceMatchesTheGoldens) {
  if (!fs::exists("/dev/nvidia0")) GTEST_SKIP() << "no NVIDIA device (/dev/nvidia0)";
  if (testing::updating_goldens()) GTEST_SKIP() << "goldens come from Mesa llvmpipe only";
  const SceneRun& run = golden_scene_run();
  FrameRenderer renderer(run.scenario.render, create_egl_context(EglTarget::kDevice));
  ASSERT_NE(renderer.gl_renderer().find("NVIDIA"), std::string::npos) << renderer.gl_renderer();
  for (std::size_t f = 0; f < kFrameSteps.size(); ++f) {
    const std::string name = frame_name(kFrameSteps[f]);
    testing::check_golden(name, name + ".nvidia",
                          render_snapshot(renderer, run.scenario, run.snapshots[f]), renderer);
  }
}

}  // namespace
}  // namespace gs::render

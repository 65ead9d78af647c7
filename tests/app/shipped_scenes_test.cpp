// The shipped scene files and the C++ scenes the core tests run (core/thesis_scenes.h) are the same
// scenes: loading the YAML and stepping it gives the C++ scene's state bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "backends/backends.h"
#include "core/body_shapes.h"
#include "core/initial_state.h"
#include "core/particle_state.h"
#include "core/thesis_scenes.h"
#include "io/scenario_yaml.h"

namespace gs::test {

Snapshot run_steps(const SimulationSetup& setup, const std::vector<ToolTrack>& tools,
                   const std::vector<HeatPass>& passes, int steps) {
  SimulationSetup cpu = setup;
  cpu.solver.backend = BackendKind::kCpu;
  std::unique_ptr<Simulation> sim = make_simulation(cpu);
  for (int s = 0; s < steps; ++s)
    sim->step(evaluate_tool_paths(tools, passes, sim->time() + cpu.solver.dt));
  return sim->snapshot();
}

void expect_same_scene(const std::string& file, const Scene& scene) {
  const Scenario yaml = load_scenario(std::string(GS_SOURCE_DIR) + "/scenarios/" + file);
  EXPECT_EQ(yaml.solver.dt, scene.setup.solver.dt) << file;
  EXPECT_EQ(yaml.body.particles_per_side, scene.setup.body.particles_per_side) << file;
  const SimulationSetup& setup = yaml;
  const Snapshot a = run_steps(setup, yaml.tools, yaml.heat_passes, 30);
  const Snapshot b = run_steps(scene.setup, scene.tools, scene.heat_passes, 30);
  ASSERT_EQ(a.fields.size(), b.fields.size()) << file;
  for (const SnapshotField& fa : a.fields) {
    const SnapshotField* fb = b.find(fa.name);
    ASSERT_NE(fb, nullptr) << file << ": " << fa.name;
    EXPECT_EQ(fa.f32, fb->f32) << file << ": " << fa.name;
    EXPECT_EQ(fa.f64, fb->f64) << file << ": " << fa.name;
    EXPECT_EQ(fa.u32, fb->u32) << file << ": " << fa.name;
  }
  EXPECT_EQ(a.tool_state, b.tool_state) << file;
  // The tools act later than 30 steps: compare their commands over the whole run too.
  for (double t = 0; t <= yaml.solver.steps * yaml.solver.dt; t += 0.01) {
    const ToolCommands ya = evaluate_tool_paths(yaml.tools, yaml.heat_passes, t);
    const ToolCommands cb = scene.commands_at(t);
    ASSERT_EQ(ya.tweezers.size(), cb.tweezers.size()) << file;
    ASSERT_EQ(ya.burners.size(), cb.burners.size()) << file;
    for (std::size_t k = 0; k < ya.tweezers.size(); ++k) {
      EXPECT_EQ(length(ya.tweezers[k].position - cb.tweezers[k].position), 0.0)
          << file << " t=" << t;
      EXPECT_EQ(ya.tweezers[k].grip, cb.tweezers[k].grip) << file << " t=" << t;
      EXPECT_EQ(ya.tweezers[k].radius, cb.tweezers[k].radius) << file;
    }
    for (std::size_t k = 0; k < ya.burners.size(); ++k) {
      EXPECT_EQ(length(ya.burners[k].position - cb.burners[k].position), 0.0) << file << " t=" << t;
      EXPECT_EQ(ya.burners[k].heat, cb.burners[k].heat) << file << " t=" << t;
      EXPECT_EQ(ya.burners[k].radius, cb.burners[k].radius) << file;
    }
  }
}

TEST(ShippedScenes, PullSpikeYamlIsTheCoreScene) {
  expect_same_scene("pull-spike.yaml", pull_spike_scene());
}

TEST(ShippedScenes, CoolingCubeYamlIsTheCoreScene) {
  expect_same_scene("cooling-cube.yaml", cooling_cube_scene());
}

TEST(ShippedScenes, LightMoveYamlIsTheCoreScene) {
  expect_same_scene("light-move.yaml", light_move_scene());
}

TEST(ShippedScenes, EveryShippedSceneValidates) {
  // docs/: the scenes of docs/physics.md's before/after frames (tools/docs-frames).
  for (const char* file :
       {"pull-spike.yaml", "cooling-cube.yaml", "light-move.yaml", "rod-gather.yaml",
        "falcon/pull-spike-falcon.yaml", "docs/surface-tension.yaml", "docs/walls.yaml",
        "docs/cold-glass.yaml"}) {
    const Scenario s = load_scenario(std::string(GS_SOURCE_DIR) + "/scenarios/" + file);
    EXPECT_NO_THROW(check_setup(s)) << file;
  }
}

// The two-body scene: each body holds V / s^3 particles within 3 % (the lattice's staircase at
// the surface), and it runs: the held end of the rod stays put while the hot gather sags.
TEST(ShippedScenes, RodGatherHoldsBothBodiesAndRuns) {
  const Scenario s = load_scenario(std::string(GS_SOURCE_DIR) + "/scenarios/rod-gather.yaml");
  ASSERT_EQ(body_count(s), 2);
  EXPECT_EQ(s.body.shape, BodyShape::kRod);
  EXPECT_EQ(s.more_bodies[0].body.shape, BodyShape::kSphere);
  const double s3 = std::pow(s.body.spacing, 3);
  for (int k = 0; k < 2; ++k) {
    const BodySpec& b = body_at(s, k);
    const double n = static_cast<double>(body_particle_count(b)), v = body_volume(b) / s3;
    EXPECT_NEAR(n, v, 0.03 * v) << "body " << k;
  }
  const int rod = static_cast<int>(body_particle_count(s.body));
  const Snapshot before = run_steps(s, s.tools, s.heat_passes, 0);
  const Snapshot after = run_steps(s, s.tools, s.heat_passes, 300);
  const auto& x0 = before.find("position")->f32;
  const auto& x1 = after.find("position")->f32;
  const auto& flags = before.find("flags")->u32;
  double sag = 0;
  int held = 0;
  for (int i = 0; i < after.count; ++i) {
    if (flags[i] & flag::kFixed) {
      ++held;
      EXPECT_EQ(x1[3 * i + 2], x0[3 * i + 2]) << i;
    }
    if (i >= rod) sag += (x0[3 * i + 2] - x1[3 * i + 2]) / (after.count - rod);
  }
  EXPECT_GT(held, 0);
  EXPECT_GT(sag, 0.0);  // [m] the gather's centre of mass went down
}

}  // namespace gs::test

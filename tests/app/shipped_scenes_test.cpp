// The shipped scene files and the C++ scenes the core tests run (core/thesis_scenes.h) are the same
// scenes: loading the YAML and stepping it gives the C++ scene's state bit for bit.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "backends/backends.h"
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
  for (const char* file : {"pull-spike.yaml", "cooling-cube.yaml", "light-move.yaml",
                           "falcon/pull-spike-falcon.yaml"}) {
    const Scenario s = load_scenario(std::string(GS_SOURCE_DIR) + "/scenarios/" + file);
    EXPECT_NO_THROW(check_setup(s)) << file;
  }
}

}  // namespace gs::test

// The thesis experiments (ch. 3) as C++ setups, the same numbers as scenarios/*.yaml and
// scenarios/presets/thesis.yaml, so tests and the benchmark run them without the YAML loader.
#pragma once

#include <vector>

#include "core/simulation.h"
#include "core/tool_path.h"

namespace gs {

struct Scene {
  SimulationSetup setup;
  std::vector<ToolTrack> tools;
  std::vector<HeatPass> heat_passes;

  ToolCommands commands_at(double t) const { return evaluate_tool_paths(tools, heat_passes, t); }
};

// scenarios/presets/thesis.yaml: the thesis's model and constants (per-step heat increments).
SimulationSetup thesis_preset();
// scenarios/cooling-cube.yaml (3.3): the whole cube at 1500 degC cooling in air, no tools.
Scene cooling_cube_scene();
// scenarios/pull-spike.yaml (3.2): heat a spot on top, grip it, pull slowly upward until it splits.
Scene pull_spike_scene();
// scenarios/light-move.yaml (3.4): a still, glowing body for the renderer's moving light.
Scene light_move_scene();
// The benchmark scene: the thesis preset at n^3 particles with every module on, a fluid body at
// 1300 degC, the burner on the top and the tweezers pulling from it (pull_spike_scene scaled).
Scene bench_scene(int particles_per_side);

}  // namespace gs

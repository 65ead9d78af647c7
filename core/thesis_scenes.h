// The thesis experiments (ch. 3) as C++ setups, the same numbers as scenarios/*.yaml and
// scenarios/presets/{glass,thesis}.yaml, so tests and the benchmark run them without the YAML
// loader.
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
// The thesis scenes as shipped until session 8 (the thesis preset with a 25 / 100 Pa s clamp,
// sigma 0.3e-3 N/m and attraction 200 m/s^2): the benchmark, the CUDA parity tests and
// ThesisScenes.* run them. Cooling (3.3): 16^3 at 1500 degC; pull (3.2): splits at ~0.66 s.
Scene thesis_cooling_cube_scene();
Scene thesis_pull_spike_scene();

// scenarios/presets/glass.yaml: glass as it is (unclamped VFT through the implicit solve, sigma
// 0.3 N/m, SI heat), the base of the shipped scenes below.
SimulationSetup glass_preset();
// scenarios/cooling-cube.yaml (3.3): a 16^3 cube at 1100 degC cooling in air, no tools.
Scene cooling_cube_scene();
// scenarios/pull-spike.yaml (3.2): heat a spot on top, grip it, pull upward until it separates.
Scene pull_spike_scene();
// scenarios/light-move.yaml (3.4): a still, glowing body for the renderer's moving light.
Scene light_move_scene();
// The benchmark scene: the thesis preset at n^3 particles with every module on, a fluid body at
// 1300 degC, the burner on the top and the tweezers pulling from it (thesis_pull_spike_scene
// scaled).
Scene bench_scene(int particles_per_side);
// The benchmark scene with the implicit viscosity solve over the VFT range up to 1e8 Pa s (the
// explicit step clamps at 25): each step carries a CG solve, whose iterations grow with the body.
Scene implicit_bench_scene(int particles_per_side);

}  // namespace gs

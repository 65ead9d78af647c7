// A scenario: everything one run needs, parsed and validated from YAML (io/scenario_yaml.cpp).
// Units are SI (temperatures in degC). Defaults live in the structs below and in the schema table
// of io/scenario_schema.cpp, which also generates docs/scenario.md.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/render_spec.h"
#include "core/sim_spec.h"
#include "core/simulation.h"
#include "core/tool_path.h"

namespace gs {

struct OutputSpec {
  std::string directory = "out";  // relative paths resolve against the working directory
  long long dump_every = 100;     // [steps] 0 = only the final state
  long long frame_every = 0;      // [steps] 0 = no frames
  // [s] cadences in simulated time (0 = by steps): dumps and frames at t = k * interval exactly
  // (dt auto lands its steps on them; a fixed dt must divide them, and they become steps)
  double dump_interval = 0;
  double frame_interval = 0;
  bool report = true;
};

// How a Novint Falcon (recorded or live) maps onto the scene: scene = R * (scale * device) +
// offset, R from XYZ Euler angles. Buttons are bit indices of the Falcon's four-button mask.
struct FalconSpec {
  double scale = 0.25;              // [-] scene metres per device metre
  Vec3d offset = {0.0, 0.0, 0.03};  // [m]
  // [deg] about x, then y, then z; 90 about x turns the device's y (up) into the scene's z (up)
  // and its z (toward the user) into the scene's -y (toward the camera of the shipped scenes)
  std::array<double, 3> rotation_deg = {90, 0, 0};
  int grip_button = 0;               // [bit] held = tweezers closed
  int mode_button = 1;               // [bit] press toggles pull <-> heat
  double tweezers_radius = 1.5e-3;   // [m]
  double burner_radius = 5.0e-3;     // [m]
  double burner_temperature = 1500;  // [degC]
  double force_scale = 1.0;          // [-] device newtons per scene newton (feedback)
  double max_force = 4.0;            // [N] clamp on the force sent to the device
};

// A scenario is the simulation setup (body, material, physics, solver: the base) and what drives,
// shows and writes the run; make_simulation, check_setup and render::FrameMaker take it as it is.
struct Scenario : SimulationSetup {
  std::string source_path;  // the file it came from
  std::string name;         // file stem unless `name:` is given
  std::string description;
  std::vector<ToolTrack> tools;
  std::vector<HeatPass> heat_passes;
  CameraSpec camera;
  LightSpec light;
  RenderSpec render;
  OutputSpec outputs;
  FalconSpec falcon;
  std::string resolved_yaml;  // the full scenario after base:, defaults and --set, as YAML text
  // Where the keys core's setup checks name were given: {"solver.dt", "FILE:LINE:COLUMN"} or
  // {"solver.dt", "--set solver.dt=1e-3"} (io/scenario_checks.h, check_setup_located).
  std::vector<std::pair<std::string, std::string>> setup_origins;
};

}  // namespace gs

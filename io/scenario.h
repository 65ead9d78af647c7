// A scenario: everything one run needs, parsed and validated from YAML (io/scenario_yaml.cpp).
// Units are SI (temperatures in degC). Defaults live in the structs below and in the schema table
// of io/scenario_schema.cpp, which also generates docs/scenario.md.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/sim_spec.h"
#include "core/tool_path.h"

namespace gs {

struct CameraKeyframe {
  double time = 0;                      // [s]
  Vec3d position = {0.0, -0.08, 0.03};  // [m]
  Vec3d target = {0.0, 0.0, 0.02};      // [m]
};

struct CameraSpec {
  std::vector<CameraKeyframe> keyframes = {CameraKeyframe{}};
  Vec3d up = {0, 0, 1};
  double fov_deg = 35.0;  // [deg] vertical field of view
};

struct LightKeyframe {
  double time = 0;                       // [s]
  Vec3d position = {0.05, -0.05, 0.08};  // [m]
};

struct LightSpec {
  std::vector<LightKeyframe> keyframes = {LightKeyframe{}};
  std::array<double, 3> color = {1, 1, 1};  // [-] linear RGB
  double ambient = 0.08;                    // [-]
};

enum class GlowMode { kThesis, kCie, kOff };
enum class GlChoice { kAuto, kEgl, kOsmesa };

struct RenderSpec {
  bool enabled = true;
  int width = 256, height = 256;  // [px]
  int volume_resolution = 128;    // [voxels] along the longest side
  double iso = 0.5;               // [-] iso threshold on the normalised density
  double step = 1.0;              // [voxels] ray-march step
  GlowMode glow = GlowMode::kCie;
  double exposure = 1.0;                                       // [-] cie mode
  double thesis_q = 0.0005;                                    // [-] thesis mode
  std::array<double, 3> wavelengths_nm = {700, 546.1, 435.8};  // thesis mode R, G, B
  std::array<double, 3> background = {0, 0, 0};                // [-] sRGB
  std::array<double, 3> glass_color = {0.2, 0.21,
                                       0.23};  // [-] surface shading added over glow and background
  double specular = 0.8, shininess = 60.0;
  GlChoice gl = GlChoice::kAuto;
};

struct OutputSpec {
  std::string directory = "out";  // relative paths resolve against the working directory
  long long dump_every = 100;     // [steps] 0 = only the final state
  long long frame_every = 0;      // [steps] 0 = no frames
  bool report = true;
};

// How a Novint Falcon (recorded or live) maps onto the scene: scene = R * (scale * device) +
// offset, R from XYZ Euler angles. Buttons are bit indices of the Falcon's four-button mask.
struct FalconSpec {
  double scale = 0.25;                             // [-] scene metres per device metre
  Vec3d offset = {0.0, 0.0, 0.03};                 // [m]
  std::array<double, 3> rotation_deg = {0, 0, 0};  // [deg] about x, then y, then z
  int grip_button = 0;                             // [bit] held = tweezers closed
  int mode_button = 1;                             // [bit] press toggles pull <-> heat
  double tweezers_radius = 1.5e-3;                 // [m]
  double burner_radius = 5.0e-3;                   // [m]
  double burner_temperature = 1500;                // [degC]
  double force_scale = 1.0;                        // [-] device newtons per scene newton (feedback)
  double max_force = 4.0;                          // [N] clamp on the force sent to the device
};

struct Scenario {
  std::string source_path;  // the file it came from
  std::string name;         // file stem unless `name:` is given
  std::string description;
  BodySpec body;
  MaterialSpec material;
  PhysicsSpec physics;
  SolverSpec solver;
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

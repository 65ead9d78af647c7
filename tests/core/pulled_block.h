// The scene of the grip reaction tests (core/grip_reaction.h; GripReaction.*, CudaGripReaction.*,
// FalconLive.*): a 10^3 block (1 mm spacing) held by its two lowest layers, at 1000 degC with heat
// and surface tension off, a uniform viscosity and no attraction, gripped 1 mm under the middle of
// its top face by tweezers of radius 2 mm that then pull it.
#pragma once

#include "core/simulation.h"
#include "core/thesis_scenes.h"
#include "core/tool_command.h"
#include "core/vec3.h"

namespace gs::test {

inline constexpr double kPulledBlockGripRadius = 2e-3;  // [m]

inline SimulationSetup pulled_block_setup(double viscosity = 25) {
  SimulationSetup s;
  s.body.particles_per_side = 10;
  s.body.center = {0, 0, 0.0105};
  s.body.temperature = 1000;
  s.body.holder = {HolderKind::kBottomLayer, 2, 0, 0};
  s.physics.heat = false;
  s.physics.surface_tension = false;
  s.physics.viscosity_min = s.physics.viscosity_max = viscosity;
  s.physics.attraction = 0;
  s.solver.dt = 1e-5;
  s.solver.backend = BackendKind::kCpu;
  return s;
}

// [m] where the grip closes: 1 mm under the middle of the top face.
inline Vec3d pulled_block_grip_point(const SimulationSetup& s) {
  const double half = 0.5 * (s.body.particles_per_side - 1) * s.body.spacing;
  return {s.body.center.x, s.body.center.y, s.body.center.z + half - 1e-3};
}

// The tweezers' command of step k = 1, 2, ...: closed, moved at `speed` [m/s] along `direction`.
inline ToolCommands pulled_block_commands(const SimulationSetup& s, Vec3d direction, double speed,
                                          int k) {
  ToolCommands c;
  c.tweezers.push_back({pulled_block_grip_point(s) + direction * (speed * k * s.solver.dt),
                        kPulledBlockGripRadius, true});
  return c;
}

// The same pull as a scripted track: up at 15 mm/s from the start.
inline Scene pulled_block_scene() {
  Scene sc;
  sc.setup = pulled_block_setup();
  ToolTrack t;
  t.kind = ToolKind::kTweezers;
  t.name = "tweezers";
  t.radius = kPulledBlockGripRadius;
  const Vec3d m0 = pulled_block_grip_point(sc.setup);
  t.keyframes = {{0.0, m0, true}, {0.01, m0 + Vec3d{0, 0, 1.5e-4}, true}};
  sc.tools.push_back(t);
  return sc;
}

}  // namespace gs::test

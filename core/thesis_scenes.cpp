#include "core/thesis_scenes.h"

namespace gs {
namespace {

// The body of both presets (thesis ch. 3): a 16 mm cube of 16^3 particles centred at z = 0.02 m
// on a rod (one layer of particles, radius 3 mm, 4 mm high), as in lampworking.
SimulationSetup cube_on_a_rod() {
  SimulationSetup s;
  s.body.particles_per_side = 16;
  s.body.spacing = 1.0e-3;
  s.body.center = {0, 0, 0.02};
  s.body.holder = {HolderKind::kRod, 1, 3.0e-3, 4.0e-3};
  return s;
}

}  // namespace

SimulationSetup thesis_preset() {
  SimulationSetup s = cube_on_a_rod();
  s.body.temperature = 1500;
  s.physics.heat_model = HeatModel::kThesisPerStep;
  s.physics.surface_detection = SurfaceDetection::kDensity;
  s.physics.surface_tension_model = SurfaceTensionModel::kMorris2000;
  s.physics.attract_gripped = true;
  s.solver.dt = 2.0e-5;
  return s;
}

Scene thesis_cooling_cube_scene() {
  Scene sc;
  sc.setup = thesis_preset();
  sc.setup.body.temperature = 1500;
  sc.setup.physics.tweezers = false;
  // At 1500 degC the whole cube is fluid: a smaller dt allows a higher viscosity clamp, so the skin
  // freezes (surface below ~869 degC) before the cube slumps.
  sc.setup.solver.dt = 5.0e-6;
  sc.setup.physics.viscosity_max = 100.0;
  sc.setup.solver.steps = 30000;
  return sc;
}

Scene thesis_pull_spike_scene() {
  Scene sc;
  sc.setup = thesis_preset();
  // A hot gather: in air the skin drops below the freeze temperature (869 degC) within ~1,500
  // steps and holds the fluid interior, while the burner keeps a spot on top hot enough to grip.
  sc.setup.body.temperature = 1000;
  // The thread splits at about 0.66 s; the run ends just after, before the still-fluid spike is
  // drawn back toward S by the attraction (2.39).
  sc.setup.solver.steps = 34000;
  const double top = sc.setup.body.center.z + 7.5e-3;
  // The gather sags about 1.5 mm before its skin freezes; the tweezers close where the glass is.
  const double grip = top - 1.5e-3;
  // The viscosity clamp (25 Pa s) makes the glass ~1e3 times runnier than at working viscosity;
  // sigma is scaled down by the same factor so the capillary number mu U / sigma of the pull (and
  // so how long a thread survives before it necks) stays that of real glass.
  sc.setup.material.surface_tension = 0.3e-3;
  // The constriction correction must rival the viscous drag of the pull (~1e2 m/s^2) to matter.
  sc.setup.physics.attraction = 200.0;
  // The flame stays on the spot from the start until 0.5 s, into the pull.
  sc.heat_passes.push_back({{0, 0, top + 1.0e-3}, {0, 0, top + 1.0e-3}, 0.0, 0.5, 5.0e-3, 1500});
  ToolTrack tw;
  tw.kind = ToolKind::kTweezers;
  tw.name = "tweezers";
  tw.radius = 2.0e-3;
  tw.keyframes = {
      {0.0, {0, 0, grip}, false}, {0.2, {0, 0, grip}, true}, {0.8, {0, 0, grip + 8.0e-3}, true}};
  sc.tools.push_back(tw);
  return sc;
}

SimulationSetup glass_preset() {
  SimulationSetup s = cube_on_a_rod();
  // Unclamped VFT through the implicit solve; colder than 729 degC (1e8 Pa s) is rigid.
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  s.physics.viscosity_max = 1.0e8;
  s.physics.freeze_viscosity = 1.0e8;
  // 0.75 of the sound limit 0.4 h / c, the tightest at these speeds.
  s.solver.dt = 2.0e-4;
  return s;
}

Scene cooling_cube_scene() {
  Scene sc;
  sc.setup = glass_preset();
  // 1100 degC (8.3e3 Pa s): glowing orange and stiff enough to keep its shape on the rod (its own
  // weight strains it by ~rho g L / (3 mu) = 1.4 % per second at the start, less as it cools).
  sc.setup.body.temperature = 1100;
  sc.setup.physics.tweezers = false;
  sc.setup.solver.steps = 2500;  // 0.5 s
  return sc;
}

Scene pull_spike_scene() {
  Scene sc;
  sc.setup = glass_preset();
  // A gather at 1000 degC (4.9e4 Pa s): it holds its shape while the flame softens its top.
  sc.setup.body.temperature = 1000;
  sc.setup.solver.steps = 5000;  // 1 s
  const double top = sc.setup.body.center.z + 7.5e-3;
  // The flame 1 mm above the top from the start into the pull; at 2000 degC (an oxygen-gas torch)
  // the top layer passes 1150 degC (4e3 Pa s) by the grip at 0.4 s.
  sc.heat_passes.push_back({{0, 0, top + 1.0e-3}, {0, 0, top + 1.0e-3}, 0.0, 0.6, 5.0e-3, 2000});
  ToolTrack tw;
  tw.kind = ToolKind::kTweezers;
  tw.name = "tweezers";
  tw.radius = 2.0e-3;
  // Grip 1 mm under the top at 0.4 s, pull 8 mm up in 0.6 s (13 mm/s, a lampworker's pace).
  const double grip = top - 1.0e-3;
  tw.keyframes = {
      {0.0, {0, 0, grip}, false}, {0.4, {0, 0, grip}, true}, {1.0, {0, 0, grip + 8.0e-3}, true}};
  sc.tools.push_back(tw);
  return sc;
}

Scene light_move_scene() {
  Scene sc;
  sc.setup = glass_preset();
  // 860 degC (1.3e6 Pa s) without heat exchange: in 0.1 s the body sags by ~1e-7 m, so it stands
  // still and glows dull red while the light circles it.
  sc.setup.body.temperature = 860;
  sc.setup.physics.heat = false;
  sc.setup.physics.tweezers = false;
  sc.setup.solver.steps = 500;
  return sc;
}

Scene bench_scene(int particles_per_side) {
  Scene sc = thesis_pull_spike_scene();
  // Fluid throughout (clamped viscosity), so every particle pays for every force.
  sc.setup.body.temperature = 1300;
  const double scale = particles_per_side / 16.0;
  const double top16 = sc.setup.body.center.z + 0.5 * (16 - 1) * sc.setup.body.spacing;
  sc.setup.body.particles_per_side = particles_per_side;
  sc.setup.body.center = {0, 0, 0.01 + 0.5 * particles_per_side * sc.setup.body.spacing};
  const double extent = std::max(0.05, particles_per_side * sc.setup.body.spacing);
  sc.setup.physics.domain_min = {-extent, -extent, 0};
  sc.setup.physics.domain_max = {extent, extent, 2 * extent + 0.02};
  const double top =
      sc.setup.body.center.z + 0.5 * (particles_per_side - 1) * sc.setup.body.spacing;
  for (HeatPass& hp : sc.heat_passes) {
    hp.from = hp.to = {0, 0, top + 1.0e-3};
    hp.radius *= scale;
  }
  for (ToolTrack& t : sc.tools) {
    t.radius *= scale;
    for (ToolKeyframe& k : t.keyframes) k.position.z += top - top16;
  }
  return sc;
}

Scene implicit_bench_scene(int particles_per_side) {
  Scene sc = bench_scene(particles_per_side);
  sc.setup.physics.viscosity_solver = ViscositySolver::kImplicit;
  sc.setup.physics.viscosity_max = 1e8;
  sc.setup.physics.freeze_viscosity = 1e9;
  return sc;
}

}  // namespace gs

# Thesis ch. 3.3 with glass as it is (presets/glass.yaml; docs/physics.md, "Cooling cube"): a cube
# cools in air, no tools. Surface particles (offset detection, each with its exposed area) lose
# heat to air at 40 degC (SI, 150 W/(m^2 K)); conduction carries heat outward from the core.
# - 1100 degC (8.3e3 Pa s), not the thesis's 1500 degC: at 1500 degC (85 Pa s) real glass slumps
#   within a fraction of a second; at 1100 degC the cube keeps its shape on the rod (its weight
#   strains it ~1.4 % per second, less as it stiffens);
# - 0.5 s: real cooling is slow (the lumped time M c / (h A) is ~50 s, the Biot number h L / k ~1),
#   so the scene shows the first half second: the skin cools, the core not yet.
# Kept in sync with gs::cooling_cube_scene() (core/thesis_scenes.cpp); tested by
# GlassScenes.CoolingCube* (tests/core/thesis_scenes_test.cpp).
base: presets/glass.yaml
name: cooling-cube
description: a 16^3 glass cube at 1100 degC cooling in air (thesis 3.3, glass as it is)
body:
  temperature: 1100
physics:
  tweezers: {enabled: false}
solver:
  end_time: 0.5                 # 2500 steps of 2e-4 s
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.08, 0.035], target: [0.0, 0.0, 0.02]}
light:
  keyframes:
    - {t: 0, position: [0.05, -0.05, 0.08]}
outputs:
  directory: out/cooling-cube
  dump_interval: 0.05
  frame_interval: 0.05

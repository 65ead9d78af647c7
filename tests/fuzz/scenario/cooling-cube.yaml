# Thesis ch. 3.3: the whole cube at 1500 degC cools in air, no tools. Surface particles
# (rho <= 0.98 rho0) lose heat to air at 40 degC; conduction carries heat outward from the core.
# At 1500 degC the whole cube is fluid, so this scene uses dt = 5e-6 s and a 100 Pa s viscosity
# clamp (explicit limit rho0 h^2 / (15 mu) = 6.0e-6 s): the skin freezes (below ~869 degC) after
# about 8,000 steps, before the cube can slump, and then holds the shape.
# Kept in sync with gs::cooling_cube_scene() (core/thesis_scenes.cpp); tested by
# ThesisScenes.CoolingCube* (tests/core/thesis_scenes_test.cpp). See docs/physics.md for which
# side cools first and why.
base: presets/thesis.yaml
name: cooling-cube
description: a 16^3 glass cube at 1500 degC cooling in air (thesis 3.3)
body:
  temperature: 1500
physics:
  viscosity: {max: 100.0}
  tweezers: {enabled: false}
solver:
  dt: 5.0e-6
  steps: 30000                  # 0.15 s; about 1 min on two cores
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.08, 0.035], target: [0.0, 0.0, 0.02]}
light:
  keyframes:
    - {t: 0, position: [0.05, -0.05, 0.08]}
outputs:
  directory: out/cooling-cube
  dump_every: 1000
  frame_every: 1000

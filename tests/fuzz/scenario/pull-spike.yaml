# Thesis ch. 3.2: heat a spot on top with the burner, grip it with the tweezers and pull slowly
# upward: the glass necks and splits, leaving a spike on the body.
# The body is a hot gather at 1000 degC: in air its skin drops below the freeze temperature
# (~869 degC) within ~1,500 steps and holds the fluid interior, while the flame keeps the spot on
# top fluid and above grip_temperature. The gather sags ~1.5 mm first, so the tweezers close 1.5 mm
# below the original top. Scene-specific choices (docs/physics.md):
# - surface_tension 0.3e-3 N/m: the viscosity clamp (25 Pa s) makes the glass ~1e3 times runnier
#   than at working viscosity; sigma is scaled by the same factor so the capillary number of the
#   pull stays that of real glass;
# - attraction 200 m/s^2: the constriction correction (2.39) must rival the viscous drag of the
#   pull to matter; it also makes the outermost gripped particles let go (they drift toward S).
# Kept in sync with gs::pull_spike_scene() (core/thesis_scenes.cpp); tested by
# ThesisScenes.PullSpike* (tests/core/thesis_scenes_test.cpp).
base: presets/thesis.yaml
name: pull-spike
description: heat, grip and pull a spike out of a glass gather (thesis 3.2)
body:
  temperature: 1000
material:
  surface_tension: 0.3e-3
physics:
  tweezers: {attraction: 200.0}
solver:
  steps: 34000                  # 0.68 s at dt = 2e-5 s: just after the split
heat_passes:                    # the flame on the spot from the start until 0.5 s, into the pull
  - {from: [0, 0, 0.0285], to: [0, 0, 0.0285], start: 0.0, duration: 0.5, radius: 5.0e-3,
     temperature: 1500}
tools:
  - kind: tweezers
    name: tweezers
    radius: 2.0e-3
    keyframes:
      - {t: 0.0, position: [0, 0, 0.026], grip: false}
      - {t: 0.2, position: [0, 0, 0.026], grip: true}
      - {t: 0.8, position: [0, 0, 0.034], grip: true}
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.08, 0.04], target: [0.0, 0.0, 0.025]}
outputs:
  directory: out/pull-spike
  dump_every: 2000
  frame_every: 1000

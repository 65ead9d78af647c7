# The golden scene (tests/render/golden_scene_test.cpp, docs/rendering.md): pull-spike made small
# enough to simulate in a few seconds on 2 cores with the CPU backend. An 8^3 gather at 1000 degC
# cools in air while the flame heats its top; at 0.01 s the tweezers grip the top and pull it up
# 4 mm by 0.032 s: the frames at steps 400, 1000 and 1600 show cooling, the pull and the neck.
# It keeps the thesis's model (the thesis preset with the overrides scenarios/pull-spike.yaml had
# until session 8: a 1000 degC gather, sigma 0.3e-3 N/m, attraction 200 m/s^2), which is cheap to
# step at this dt; the shipped pull-spike now runs glass as it is (docs/physics.md).
# Changing anything here changes the goldens: run tools/update-goldens and look at them.
base: ../../scenarios/presets/thesis.yaml
name: golden-scene
description: cool an 8^3 gather, heat its top, grip and start a pull (golden frames)
body:
  particles_per_side: 8
  temperature: 1000
  holder: {kind: rod, radius: 2.0e-3, height: 2.0e-3}
material:
  surface_tension: 0.3e-3
physics:
  tweezers: {attraction: 200.0}
solver:
  steps: 1600                   # 0.032 s at dt = 2e-5 s
  backend: cpu                  # the goldens pin the CPU backend's state on every host
  threads: 1                    # same state for any count; two ran 20-50x slower on a loaded box
heat_passes:                    # the flame 3 mm above the top layer for the whole scene
  - {from: [0, 0, 0.0265], to: [0, 0, 0.0265], start: 0.0, duration: 0.032, radius: 3.0e-3,
     temperature: 1500}
tools:
  - kind: tweezers
    name: tweezers
    radius: 1.5e-3
    keyframes:
      - {t: 0.0, position: [0, 0, 0.0235], grip: false}
      - {t: 0.01, position: [0, 0, 0.0235], grip: true}
      - {t: 0.032, position: [0, 0, 0.0275], grip: true}
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.04, 0.024], target: [0.0, 0.0, 0.0215]}
render:
  width: 128
  height: 160
  glow: cie
  glass_color: [0.2, 0.21, 0.23]
# glasssim run writes the goldens' steps as frames 2, 5 and 8 (the test does not use outputs).
outputs: {directory: out/golden-scene, dump_every: 0, frame_every: 200}

# Two bodies (docs/scenario.md, `bodies`): a glass rod held at its lower end, as a lampworker holds
# a rod, and a hot gather (a sphere of glass) joined to its top end, sagging over it. The rod
# (radius 3 mm, 20 mm long, its two lowest layers fixed) is at 900 degC, just above the freeze
# temperature (~869 degC): it stays stiff at the viscosity clamp; the gather (radius 6 mm) is at
# 1300 degC. They touch one spacing apart on the same lattice, so they are one piece of glass from
# the first step. The flame plays on the gather's top; the floor is no-slip (the default).
# Tested by ShippedScenes.RodGather* (tests/app/shipped_scenes_test.cpp).
base: presets/thesis.yaml
name: rod-gather
description: a held glass rod with a hot gather on its end (two bodies)
bodies:
  - shape: rod
    radius: 3.0e-3
    length: 20.0e-3
    axis: [0, 0, 1]
    center: [0, 0, 0.015]       # layers at z = 5.5 .. 24.5 mm
    temperature: 900
    holder: {kind: bottom_layer, layers: 2}
  - shape: sphere
    radius: 6.0e-3
    center: [0, 0, 0.0315]      # lowest particle at z = 25.5 mm: one spacing above the rod
    temperature: 1300
    holder: {kind: none}
physics:
  tweezers: {enabled: false}
solver:
  steps: 10000                  # 0.2 s at dt = 2e-5 s
heat_passes:
  - {from: [0, 0, 0.040], to: [0, 0, 0.040], start: 0.0, duration: 0.2, radius: 4.0e-3,
     temperature: 1500}
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.09, 0.03], target: [0.0, 0.0, 0.022]}
outputs:
  directory: out/rod-gather
  dump_every: 2000
  frame_every: 1000

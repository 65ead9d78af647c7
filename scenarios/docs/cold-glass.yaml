# docs/physics.md, "Rigid pieces of cold glass", frames (tools/docs-frames): a cold 10^3 cube
# (600 degC: VFT 6e10 Pa s, past freeze_above = 1e8 Pa s, so every particle is rigid) let go
# 10.5 mm above the floor with nothing holding it: it falls as one rigid piece, lands after
# sqrt(2 x 10.5 mm / g) = 0.046 s and rests on the floor. The thesis held frozen particles in
# place, so it would have hung where it started for good; that cannot be selected any more. Seen
# from the side at the floor's height (the floor is the frame's middle row); heat off.
base: ../presets/glass.yaml
name: cold-glass
description: a cold rigid 10^3 cube falling to the floor and resting there (docs frames)
body:
  particles_per_side: 10
  center: [0, 0, 0.015]         # [m] lowest layer at 10.5 mm
  temperature: 600              # [degC]
  holder: {kind: none}
physics:
  heat: {enabled: false}
  tweezers: {enabled: false}
solver:
  end_time: 0.1                 # 500 steps of 2e-4 s
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.07, 0.0], target: [0.0, 0.0, 0.0]}
render:
  width: 200
  height: 200
outputs:
  directory: out/docs/cold-glass
  dump_interval: 0.01
  frame_interval: 0.05

# A small, fast scene for the CLI tests: a hot 6^3 cube on a rod, heated, gripped and pulled.
name: tiny
body:
  particles_per_side: 6
  spacing: 1.0e-3
  center: [0, 0, 0.01]
  temperature: 1300
  holder: {kind: bottom_layer, layers: 1}
solver:
  steps: 40
tools:
  - kind: tweezers
    name: tweezers
    radius: 1.5e-3
    keyframes:
      - {t: 0, position: [0, 0, 0.0125], grip: true}
      - {t: 0.01, position: [0, 0, 0.0135], grip: true}
  - kind: burner
    name: burner
    radius: 4.0e-3
    keyframes:
      - {t: 0, position: [0.003, 0, 0.012], heat: true}
render:
  width: 64
  height: 64
  volume_resolution: 32
outputs:
  dump_every: 10
  frame_every: 20

# Thesis ch. 3.4: moving the light moves the white highlight. A still body at 860 degC glowing
# dull red (glass as it is, presets/glass.yaml: 1.3e6 Pa s, so in 0.1 s it sags by ~1e-7 m; heat
# exchange off, so it does not cool), with the point light circling it over 500 steps; one frame
# every 25 steps. Kept in sync with gs::light_move_scene() (core/thesis_scenes.cpp).
base: presets/glass.yaml
name: light-move
description: a still glowing body under a moving light (thesis 3.4)
body:
  temperature: 860
physics:
  heat: {enabled: false}
  tweezers: {enabled: false}
solver:
  steps: 500                    # 0.1 s at dt = 2e-4 s
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.08, 0.035], target: [0.0, 0.0, 0.02]}
light:
  keyframes:
    - {t: 0.0, position: [0.06, 0.0, 0.05]}
    - {t: 0.025, position: [0.0, -0.06, 0.05]}
    - {t: 0.05, position: [-0.06, 0.0, 0.05]}
    - {t: 0.075, position: [0.0, 0.06, 0.05]}
    - {t: 0.1, position: [0.06, 0.0, 0.05]}
outputs:
  directory: out/light-move
  dump_every: 0
  frame_every: 25

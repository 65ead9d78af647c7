# Thesis ch. 3.4: moving the light moves the white highlight. A still body (860 degC: below the
# freeze temperature, heat exchange off, so nothing moves or cools) glowing dull red, with the point
# light circling it over 500 steps; one frame every 25 steps.
# Kept in sync with gs::light_move_scene() (core/thesis_scenes.cpp).
base: presets/thesis.yaml
name: light-move
description: a still glowing body under a moving light (thesis 3.4)
body:
  temperature: 860
physics:
  heat: {enabled: false}
  tweezers: {enabled: false}
solver:
  steps: 500                    # 0.01 s at dt = 2e-5 s
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.08, 0.035], target: [0.0, 0.0, 0.02]}
light:
  keyframes:
    - {t: 0.0, position: [0.06, 0.0, 0.05]}
    - {t: 0.0025, position: [0.0, -0.06, 0.05]}
    - {t: 0.005, position: [-0.06, 0.0, 0.05]}
    - {t: 0.0075, position: [0.0, 0.06, 0.05]}
    - {t: 0.01, position: [0.06, 0.0, 0.05]}
outputs:
  directory: out/light-move
  dump_every: 0
  frame_every: 25

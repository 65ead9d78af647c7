# Thesis ch. 3.2 with glass as it is (presets/glass.yaml; docs/physics.md, "Pull spike"): heat a
# spot on top with the flame, grip it with the tweezers and pull upward: the softened glass necks
# into a thread, which separates and leaves a spike on the body.
# - body at 1000 degC (4.9e4 Pa s): a gather that holds its shape (its weight strains it ~0.2 %
#   per second) while the flame softens its top;
# - flame at 2000 degC (an oxygen-gas torch; the thesis's 1500 degC heats too slowly), 1 mm above
#   the top from the start until 0.6 s: with the SI burner term (2000 W/(m^2 K)) the top layer
#   reaches ~1160 degC (3.5e3 Pa s) by the grip and ~1240 degC (1e3 Pa s) during the pull, while
#   conduction (D = k / (rho c) = 4.5e-7 m^2/s) softens only ~1 mm below it in that time (with
#   the grip at 0.2 s the softened layer is too stiff: at 0.8 s the neck still holds);
# - tweezers close at 0.4 s 1 mm under the top and pull 8 mm up in 0.6 s (13 mm/s, a lampworker's
#   pace); the gripped particles follow the tool. Surface tension (0.3 N/m) cannot neck the thread
#   here: its capillary time mu R / sigma is minutes at these viscosities, so the pull does it;
#   the thread separates when it is about one particle thin, the resolution's limit.
# Kept in sync with gs::pull_spike_scene() (core/thesis_scenes.cpp); tested by
# GlassScenes.PullSpike* (tests/core/thesis_scenes_test.cpp).
base: presets/glass.yaml
name: pull-spike
description: heat, grip and pull a spike out of a glass gather (thesis 3.2, glass as it is)
body:
  temperature: 1000
solver:
  end_time: 1.0                 # 5000 steps of 2e-4 s: the pull's end, after the separation
heat_passes:
  - {from: [0, 0, 0.0285], to: [0, 0, 0.0285], start: 0.0, duration: 0.6, radius: 5.0e-3,
     temperature: 2000}
tools:
  - kind: tweezers
    name: tweezers
    radius: 2.0e-3
    keyframes:
      - {t: 0.0, position: [0, 0, 0.0265], grip: false}
      - {t: 0.4, position: [0, 0, 0.0265], grip: true}
      - {t: 1.0, position: [0, 0, 0.0345], grip: true}
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.06, 0.035], target: [0.0, 0.0, 0.026]}
outputs:
  directory: out/pull-spike
  dump_interval: 0.05
  frame_interval: 0.05

# docs/physics.md, "Surface tension", before/after frames (tools/docs-frames): a free 12^3 cube of
# hot glass with no gravity, heat or tools, at a constant 10 Pa s and sigma 0.3 N/m, for 0.5 s.
# As it stands it takes the default, akinci2013 (no surface flag needed), which rounds it toward a
# sphere; tools/docs-frames runs it again with the thesis's CSF,
#   --set physics.surface_tension.model=morris2000
# (on the thesis's density-flagged particles whatever physics.heat.surface_detection says), which
# keeps it a cube: its force vanishes once the free surface has settled. The capillary time
# mu R / sigma is 0.2 s; the explicit viscous limit rho0 h^2 / (15 mu) is 6e-5 s.
name: surface-tension
description: a free 12^3 cube at 10 Pa s and 0.3 N/m rounding under surface tension (docs frames)
body:
  particles_per_side: 12
  spacing: 1.0e-3               # [m]
  center: [0, 0, 0.02]          # [m]
  temperature: 1100             # [degC] only the glow: the viscosity is constant, heat is off
  holder: {kind: none}
material:
  preset: borosilicate
  surface_tension: 0.3          # [N/m]
physics:
  gravity: {enabled: false}
  heat: {enabled: false}
  tweezers: {enabled: false}
  viscosity: {constant: 10, solver: explicit}  # [Pa s]
  surface_tension: {model: akinci2013}
solver:
  dt: 5.0e-5                    # [s]
  end_time: 0.5
  precision: float
camera:
  keyframes:
    - {t: 0, position: [0.028, -0.037, 0.038], target: [0.0, 0.0, 0.02]}
render:
  width: 200
  height: 200
outputs:
  directory: out/docs/surface-tension
  dump_interval: 0.1
  frame_interval: 0.25

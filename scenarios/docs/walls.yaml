# docs/physics.md, "Integration and domain" (walls), before/after frames (tools/docs-frames): a hot
# 12^3 cube at a constant 10 Pa s standing on the floor slumps under gravity for 0.1 s (the
# gravity-viscous time mu / (rho0 g L) is 0.04 s), seen from the side at the floor's height (the
# floor is the frame's middle row). As it stands the floor is no slip (the default);
# tools/docs-frames runs it again with the thesis's free slip
#   --set physics.walls.floor.condition=free_slip
# and with Coulomb friction (condition friction, coefficient 0.5). Surface tension is the thesis's
# morris2000 on density-flagged particles, in effect absent on a settled surface, so that the
# floor alone differs (with akinci2013, the default, its cohesion rounds this cube rather than
# letting it slump: top 9.75 mm at 0.1 s against 7.16, 64 of the 144 base particles stay within
# 1e-6 m on no slip against 100); no heat or tools.
name: walls
description: a hot 12^3 cube slumping on the floor, no slip (docs frames)
body:
  particles_per_side: 12
  spacing: 1.0e-3               # [m]
  center: [0, 0, 0.0055001]     # [m] the lowest layer on the floor (1e-7 m above it)
  temperature: 1100             # [degC] only the glow: the viscosity is constant, heat is off
  holder: {kind: none}
material:
  preset: borosilicate
physics:
  heat: {enabled: false}
  tweezers: {enabled: false}
  viscosity: {constant: 10, solver: explicit}  # [Pa s]
  surface_tension: {model: morris2000}
  walls:
    floor: {condition: no_slip}
solver:
  dt: 5.0e-5                    # [s] explicit viscous limit rho0 h^2 / (15 mu) = 6e-5 s
  end_time: 0.1
  precision: float
camera:
  keyframes:
    - {t: 0, position: [0.0, -0.045, 0.0], target: [0.0, 0.0, 0.0]}
render:
  width: 240
  height: 240
outputs:
  directory: out/docs/walls
  dump_interval: 0.05
  frame_interval: 0.1

# Glass as it is: borosilicate (io/material_presets.cpp) at its own VFT viscosity, unclamped, its
# surface tension (0.3 N/m) and heat in SI rates. The base of the shipped scenes (pull-spike,
# cooling-cube, light-move; docs/physics.md, "The shipped scenes"). presets/thesis.yaml keeps the
# thesis's constants (per-step heat, a 25 Pa s clamp, a thousandth of the surface tension) for
# reproducing the thesis only. What differs from the defaults, and why:
# - viscosity: the implicit solve of Weiler et al. 2018, which has no viscous dt limit, with
#   max = freeze_above = 1e8 Pa s: no particle is clamped; glass colder than 729 degC (where VFT
#   passes 1e8 Pa s, beyond the softening point's 10^6.6) is held rigid: under its own weight a
#   16 mm body at 1e8 Pa s strains by rho g L / mu ~ 4e-6 per second.
# - dt 2e-4 s: 0.75 of the sound limit 0.4 h / c = 2.67e-4 s (c = 3 m/s, h = 2 mm), the tightest
#   one (surface tension's is 7.7e-4 s, the body force's 3e-3 s); the viscous limit of the
#   explicit step at 1e4 Pa s would be 6e-8 s.
# Defaults kept on purpose: heat model si (air 150 W/(m^2 K), flame 2000 W/(m^2 K)), surface
# tension akinci2013 with offset surface detection, tweezers attraction 2 m/s^2, grip above
# 900 degC. Keep in sync with gs::glass_preset() in core/thesis_scenes.cpp.
body:
  particles_per_side: 16        # the thesis's 16 x 16 x 16 = 4096 particles
  spacing: 1.0e-3               # [m]
  center: [0, 0, 0.02]          # [m]
  holder: {kind: rod, radius: 3.0e-3, height: 4.0e-3}  # glass on a rod, as in lampworking
material:
  preset: borosilicate
physics:
  viscosity: {solver: implicit, max: 1.0e8, freeze_above: 1.0e8}  # [Pa s]
solver:
  dt: 2.0e-4                    # [s]
  precision: float

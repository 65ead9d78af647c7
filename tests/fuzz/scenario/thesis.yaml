# The thesis's model and constants (SPEC.md; 2010 master's thesis, ch. 2), as a base for the
# scenes of ch. 3. Geometry and mechanics are SI; heat uses the thesis's per-step increments
# (physics.heat.model: thesis), so its speed depends on dt:
#   this preset assumes solver.dt = 2e-5 s, i.e. 50,000 steps per simulated second; at that dt the
#   thesis's alpha = 1e-4 per step cools surface particles at 5 /s (e-folding time 0.2 s), about 100x
#   faster than real air cooling of glass (the thesis aims at qualitative realism, ch. 1).
#   The thesis's kernel lengths are taken in lattice spacings (its scene unit): conduction uses
#   lambda * spacing^3 * sum_j (T_j - T_i) W_poly6 (docs/physics.md).
# Keep in sync with gs::thesis_preset() in core/thesis_scenes.cpp.
body:
  particles_per_side: 16        # ch. 3: 16 x 16 x 16 = 4096 particles
  spacing: 1.0e-3               # [m]
  center: [0, 0, 0.02]          # [m]
  temperature: 1500             # [degC]
  holder: {kind: rod, radius: 3.0e-3, height: 4.0e-3}  # glass on a rod, as in lampworking
material:
  preset: borosilicate
  density: 2230                 # [kg/m^3]
  vft: {a: -3.09, b: 7071, t0: 91}  # (2.17) thesis A = -2.09 for poise, -3.09 for Pa s; T in degC
  conductivity: 1.2             # [W/(m K)] (used by heat model si only)
  heat_capacity: 1200           # [J/(kg K)] (si only)
  surface_tension: 0.3          # [N/m] sigma; the thesis gives none
physics:
  gravity: {enabled: true, vector: [0, 0, -9.81]}
  kernel: {support_ratio: 2.0}  # h = 2 spacings
  pressure: {speed_of_sound: 3.0}  # (2.15) k_p = c^2 [m^2/s^2]
  viscosity:
    enabled: true
    min: 1.0                    # [Pa s]
    max: 25.0                   # [Pa s] explicit limit rho0 h^2 / (15 mu) = 3.0e-5 s > dt
    freeze_above: 1.0e6         # [Pa s] colder than ~869 degC: rigid
  heat:
    enabled: true
    model: thesis
    air_temperature: 40         # [degC] T_r (2.19)
    surface_detection: density  # the thesis's surface particles: a density deficit
    surface_density_ratio: 0.98 # rho <= 0.98 rho0 is a surface particle
    thesis: {lambda: 0.0002, alpha: 0.0001, alpha_b: 0.001}  # per step (2.18-2.20)
  surface_tension: {enabled: true, model: morris2000}  # the thesis's colour-field CSF
  tweezers: {enabled: true, attraction: 2.0, grip_temperature: 900,  # (2.39) k_p [m/s^2]
             attract_gripped: true}  # gripped glass drifts toward S by dt k_p (2.6): per step
  domain: {min: [-0.05, -0.05, 0.0], max: [0.05, 0.05, 0.1], restitution: 0.0}
solver:
  dt: 2.0e-5                    # [s] the dt the thesis constants above are tuned for
  precision: float

# Candidate knob settings of the quality presets (docs/tradeoff.md, "Quality presets") on
# cooling-cube: resolution (particles per side and spacing zipped, the 16 mm cube kept), the
# adaptive step's safety factor and precision, against 20^3, dt_safety 0.25, double.
#   OMP_NUM_THREADS=1 glasssim tradeoff scenarios/sweeps/quality-cooling-cube.yaml \
#     --error temperature_l2_degC
# Seven cases, about 5 min on one core.
base: ../cooling-cube.yaml
out: quality-cooling-cube
set:
  physics.heat.model: si
  solver.dt: auto
  solver.end_time: 0.03
  solver.threads: 1
  solver.backend: cpu
  outputs.frame_every: 0
  outputs.dump_every: 0
zip:
  body.particles_per_side: [12, 12, 16, 16, 16, 16, 20]
  body.spacing: [1.3333333e-3, 1.3333333e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 0.8e-3]
  solver.dt_safety: [0.9, 0.5, 0.9, 0.5, 0.5, 0.25, 0.25]
  solver.precision: [float, float, float, float, double, double, double]
reference: {body.particles_per_side: 20}

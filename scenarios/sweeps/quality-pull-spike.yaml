# Candidate knob settings of the quality presets (docs/tradeoff.md, "Quality presets") on
# pull-spike to its split: resolution (particles per side and spacing zipped, the 16 mm gather
# kept), the adaptive step's safety factor and precision, against 16^3, dt_safety 0.25, double.
#   OMP_NUM_THREADS=1 glasssim tradeoff scenarios/sweeps/quality-pull-spike.yaml
# Five cases, about 12 min on one core.
base: ../pull-spike.yaml
out: quality-pull-spike
set:
  physics.heat.model: si
  solver.dt: auto
  solver.end_time: 0.68
  solver.threads: 1
  solver.backend: cpu
  outputs.frame_every: 0
  outputs.dump_every: 0
zip:
  body.particles_per_side: [12, 16, 16, 16, 16]
  body.spacing: [1.3333333e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3]
  solver.dt_safety: [0.9, 0.9, 0.5, 0.5, 0.25]
  solver.precision: [float, float, float, double, double]
reference: {solver.dt_safety: 0.25}

# The implicit viscosity solver's CG tolerance (a knob of the quality presets, docs/tradeoff.md)
# on cooling-cube with the implicit solve, against 1e-8 in double.
#   OMP_NUM_THREADS=1 glasssim tradeoff scenarios/sweeps/quality-tolerance.yaml \
#     --error volume_fraction_l2
base: ../cooling-cube.yaml
out: quality-tolerance
set:
  physics.heat.model: si
  physics.viscosity.solver: implicit
  solver.dt: auto
  solver.dt_safety: 0.5
  solver.end_time: 0.03
  solver.threads: 1
  solver.backend: cpu
  outputs.frame_every: 0
  outputs.dump_every: 0
zip:
  physics.viscosity.tolerance: [1.0e-2, 1.0e-3, 1.0e-4, 1.0e-6, 1.0e-8]
  solver.precision: [float, float, float, float, double]
reference: {physics.viscosity.tolerance: 1.0e-8}

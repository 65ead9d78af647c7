# The speed-accuracy trade of cooling-cube (docs/sweep.md, "Trade-off"): time step and viscosity
# solver (zipped: the explicit step needs dt <= 7.5e-6 s at the cube's 100 Pa s) over both
# precisions, measured against the smallest explicit step in double at the same simulated time.
#   glasssim tradeoff scenarios/sweeps/cooling-cube-tradeoff.yaml --error temperature_l2_degC
#   tools/plot-tradeoff cooling-cube-tradeoff/tradeoff.csv
# The cube at the thesis's 1500 degC with viscosity capped at 100 Pa s (VFT gives ~85 there), so
# that the explicit rows are stable at these steps; the shipped scene's 1100 degC (8e3 Pa s) would
# need an explicit dt of ~1e-7 s. Eight cases, about 10 min on two CPU cores.
base: ../cooling-cube.yaml
out: cooling-cube-tradeoff
set:
  body.temperature: 1500
  physics.viscosity.max: 100
  solver.end_time: 0.15
  outputs.frame_every: 0
grid:
  solver.precision: [float, double]
zip:
  physics.viscosity.solver: [implicit, implicit, explicit, explicit]
  solver.dt: [2.0e-5, 1.0e-5, 5.0e-6, 2.5e-6]
reference: {solver.precision: double, solver.dt: 2.5e-6}
compare: {time: 0.15}

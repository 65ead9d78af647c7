# The speed-accuracy trade of cooling-cube (docs/sweep.md, "Trade-off"): time step and viscosity
# solver (zipped: the explicit step needs dt <= 7.5e-6 s at the cube's 100 Pa s) over both
# precisions, measured against the smallest explicit step in double at the same simulated time.
#   glasssim tradeoff scenarios/sweeps/cooling-cube-tradeoff.yaml --error temperature_l2_degC
#   tools/plot-tradeoff cooling-cube-tradeoff/tradeoff.csv
# Heat in SI rates: the thesis preset's per-step increments would make each dt other physics
# (docs/accuracy.md, "Convergence"). Eight cases, about 10 min on two CPU cores.
base: ../cooling-cube.yaml
out: cooling-cube-tradeoff
set:
  physics.heat.model: si
  solver.end_time: 0.15
  outputs.frame_every: 0
grid:
  solver.precision: [float, double]
zip:
  physics.viscosity.solver: [implicit, implicit, explicit, explicit]
  solver.dt: [2.0e-5, 1.0e-5, 5.0e-6, 2.5e-6]
reference: {solver.precision: double, solver.dt: 2.5e-6}
compare: {time: 0.15}

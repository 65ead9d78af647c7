# Sixteen small cases (cooling-cube's 4,096 particles, 0.03 s each), too small for one to fill a
# GPU: the measurement of `sweep --jobs N` (docs/tradeoff.md, "Sweep throughput"), run by
#   tools/sweep-throughput scenarios/sweeps/gpu-throughput.yaml
# which runs it with --jobs 1, 4 and 8 and prints cases per hour for each. The cases differ in
# their cost (dt_safety), so that a work queue matters.
base: ../cooling-cube.yaml
out: gpu-throughput
set:
  physics.heat.model: si
  solver.dt: auto
  solver.end_time: 0.03
  solver.backend: auto
  outputs.frame_every: 0
  outputs.dump_every: 0
grid:
  body.temperature: [1400, 1450, 1500, 1550]
  solver.dt_safety: [0.3, 0.4, 0.5, 0.6]

# The three quality presets themselves on cooling-cube (docs/tradeoff.md, "Quality presets"),
# swept as one key, against reference, at 0.01 s.
#   OMP_NUM_THREADS=1 glasssim tradeoff scenarios/sweeps/quality-presets.yaml \
#     --error temperature_l2_degC
base: ../cooling-cube.yaml
out: quality-presets
set:
  physics.heat.model: si
  solver.end_time: 0.01
  solver.threads: 1
  solver.backend: cpu
  outputs.frame_every: 0
  outputs.dump_every: 0
grid:
  quality: [draft, balanced, reference]
reference: {quality: reference}

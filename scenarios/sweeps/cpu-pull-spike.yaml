# The speed-accuracy trade of the shipped pull-spike (glass as it is: implicit viscosity, VFT
# unclamped) on one CPU core, to its end (1.0 s, after the separation): the cases of
# gpu-pull-spike.yaml (resolution with particles per side and spacing zipped, the 16 mm gather
# kept; dt; the implicit solve's tolerance; precision) against 20^3, dt 1e-4 s, tolerance 1e-6,
# double, then the three quality presets' knobs spelled out (docs/tradeoff.md).
#   OMP_NUM_THREADS=1 glasssim tradeoff scenarios/sweeps/cpu-pull-spike.yaml
# Nine cases, about 18 min on one core (docs/tradeoff.md, 2026-12-24).
base: ../pull-spike.yaml
out: cpu-pull-spike
set:
  solver.backend: cpu
  solver.threads: 1
  outputs.frame_interval: 0
  outputs.dump_interval: 0.01     # first split to 0.01 s in every case (dt auto included)
zip:
  body.particles_per_side: [12, 16, 16, 16, 16, 20, 12, 16, 20]
  body.spacing: [1.3333333e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 0.8e-3, 1.3333333e-3, 1.0e-3, 0.8e-3]
  solver.dt: [2.0e-4, 2.0e-4, 2.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, auto, auto, auto]
  solver.dt_safety: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.9, 0.9, 0.25]
  physics.viscosity.tolerance: [1.0e-3, 1.0e-3, 1.0e-4, 1.0e-4, 1.0e-6, 1.0e-6, 1.0e-3, 1.0e-4, 1.0e-6]
  solver.precision: [float, float, float, float, double, double, float, float, double]
reference: {body.particles_per_side: 20, solver.dt: 1.0e-4}

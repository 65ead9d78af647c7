# The speed-accuracy trade of the shipped pull-spike (glass as it is: implicit viscosity, VFT
# unclamped) on a GPU, to its end (1.0 s, after the separation): resolution (particles per side
# and spacing zipped, the 16 mm gather kept), dt, the implicit solve's tolerance and precision,
# against 20^3, dt 1e-4 s, tolerance 1e-6, double (docs/tradeoff.md, "On the GPU").
#   glasssim tradeoff scenarios/sweeps/gpu-pull-spike.yaml
# Six cases, about 3 min on an H100/H200.
base: ../pull-spike.yaml
out: gpu-pull-spike
set:
  solver.backend: cuda
  outputs.frame_interval: 0
  outputs.dump_interval: 0
zip:
  body.particles_per_side: [12, 16, 16, 16, 16, 20]
  body.spacing: [1.3333333e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 0.8e-3]
  solver.dt: [2.0e-4, 2.0e-4, 2.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]
  physics.viscosity.tolerance: [1.0e-3, 1.0e-3, 1.0e-4, 1.0e-4, 1.0e-6, 1.0e-6]
  solver.precision: [float, float, float, float, double, double]
reference: {body.particles_per_side: 20}

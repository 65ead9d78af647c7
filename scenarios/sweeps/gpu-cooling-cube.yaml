# The speed-accuracy trade of the shipped cooling-cube (glass as it is, 1100 degC) on a GPU, to
# its end (0.5 s): resolution (particles per side and spacing zipped, the 16 mm cube kept), dt and
# precision, against 20^3, dt 1e-4 s, double (docs/tradeoff.md, "On the GPU").
#   glasssim tradeoff scenarios/sweeps/gpu-cooling-cube.yaml --error temperature_l2_degC
# Five cases, about 2 min on an H100/H200.
base: ../cooling-cube.yaml
out: gpu-cooling-cube
set:
  solver.backend: cuda
  outputs.frame_interval: 0
  outputs.dump_interval: 0
zip:
  body.particles_per_side: [12, 16, 16, 16, 20]
  body.spacing: [1.3333333e-3, 1.0e-3, 1.0e-3, 1.0e-3, 0.8e-3]
  solver.dt: [2.0e-4, 2.0e-4, 1.0e-4, 1.0e-4, 1.0e-4]
  solver.precision: [float, float, float, double, double]
reference: {body.particles_per_side: 20}

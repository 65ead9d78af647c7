# The render knobs of the quality presets (docs/tradeoff.md): the density volume's size and the
# ray-march step, one 256 x 256 frame of cooling-cube after 0.002 s, against 256 voxels and a
# half-voxel step. The physics is the same in every case: the wall times differ by the render.
#   OMP_NUM_THREADS=1 glasssim tradeoff scenarios/sweeps/quality-render.yaml \
#     --error image_mean_error_255
base: ../cooling-cube.yaml
out: quality-render
set:
  physics.heat.model: si
  solver.end_time: 0.002
  solver.threads: 1
  solver.backend: cpu
  outputs.frame_every: 400
  outputs.dump_every: 0
grid:
  render.volume_resolution: [64, 128, 256]
  render.step: [2, 1, 0.5]
reference: {render.volume_resolution: 256, render.step: 0.5}

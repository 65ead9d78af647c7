// Host side of the volumes: fits the grid to the particles and runs the GS_HD splat of
// splat_volume.h over all (slice, particle) pairs with OpenMP.
#pragma once

#include <vector>

#include "render/renderer.h"
#include "render/splat_volume.h"

namespace gs::render {

struct Volume {
  VolumeGrid grid;
  std::vector<float> texels;  // [-, degC] (nz * ny * nx * 2) density, temperature interleaved
  std::vector<float> density_sum, temperature_sum, temperature_weight;  // SplatSums storage
};

// The particles' bounding box grown by one h on each side, `resolution` cubic voxels along its
// longest side, the other sides rounded up to whole voxels and centred on the box.
// (fit_volume_grid_to_box of the particles' bounding box.)
VolumeGrid fit_volume_grid(const ParticlesView& particles, int resolution);

// Integral of the unit splat kernel (2.34) over its ball: 4 pi h^3 (1/3 - 2/5 + 1/7) = 32 pi h^3 /
// 105.
double density_kernel_volume(double h);

// Density factor: 1 / (what a uniform lattice of `spacing` sums to: particles per volume times the
// kernel's integral), so glass at rest reads 1 and the density integrates to count * spacing^3.
double density_scale(double h, double spacing);

// Fills `out` (reusing its buffers); throws RunError for a non-finite position or bad h / spacing.
void build_volume(const ParticlesView& particles, int resolution, Volume& out);

// Voxel index box [lo, hi] of the voxels whose density reaches `threshold`, grown by one voxel (the
// reach of a trilinear sample) and clipped to the grid; lo > hi on some axis when there are none.
struct VoxelBox {
  int lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};
VoxelBox active_box(const Volume& volume, float threshold);
// The box of the voxels that reach the threshold, `reached`, grown by one voxel and clipped to g
// (what active_box returns for it).
VoxelBox grow_active_box(const VoxelBox& reached, const VolumeGrid& g);

}  // namespace gs::render

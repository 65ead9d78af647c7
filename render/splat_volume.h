// Particle-to-volume splatting for the ray-marcher: the density volume (SPEC 2.34) and the
// temperature volume (SPEC 2.37) of Kanamori's thesis (2010, sec. 2.4-2.5), sampled at voxel
// centres. Written once as GS_HD functions: the CPU scatters with splat_particle_slice over (slice,
// particle) with OpenMP; the CUDA volume (render/cuda/cuda_volume.cu) gathers, one thread per voxel
// over the particles of nearby bins, with the same kernel weights and texel_from_sums.
#pragma once

#include <cmath>

#include "core/gs_hd.h"

namespace gs::render {

GS_HD GS_INLINE int max_int(int a, int b) {
  return a > b ? a : b;
}
GS_HD GS_INLINE int min_int(int a, int b) {
  return a < b ? a : b;
}

// A box of nx * ny * nz cubic voxels; voxel (i, j, k) has its centre at origin + (i + 1/2) * voxel.
struct VolumeGrid {
  float origin[3] = {0, 0, 0};  // [m] corner of voxel (0, 0, 0)
  float voxel = 0;              // [m] edge of a (cubic) voxel
  int nx = 0, ny = 0, nz = 0;   // [voxels]
};

// The grid for particles whose bounding box is [lo, hi]: the box grown by h on each side,
// `resolution` cubic voxels along its longest side, the other sides rounded up to whole voxels and
// centred on the box. In double, so host and device give the same grid.
GS_HD GS_INLINE VolumeGrid fit_volume_grid_to_box(const double particles_lo[3],
                                                  const double particles_hi[3],
                                                  double support_radius, int resolution) {
  double lo[3], hi[3], longest = 0;
  for (int a = 0; a < 3; ++a) {
    lo[a] = particles_lo[a] - support_radius;
    hi[a] = particles_hi[a] + support_radius;
    longest = hi[a] - lo[a] > longest ? hi[a] - lo[a] : longest;
  }
  VolumeGrid g;
  g.voxel = static_cast<float>(longest / resolution);
  int* dims[3] = {&g.nx, &g.ny, &g.nz};
  for (int a = 0; a < 3; ++a) {
    const int cells = static_cast<int>(std::ceil((hi[a] - lo[a]) / g.voxel - 1e-6));
    *dims[a] = min_int(max_int(cells, 1), resolution);
    g.origin[a] = static_cast<float>(0.5 * (lo[a] + hi[a]) - 0.5 * *dims[a] * g.voxel);
  }
  return g;
}

struct SplatParticles {
  int count = 0;
  const float* position = nullptr;     // [m] (count * 3) xyz interleaved
  const float* temperature = nullptr;  // [degC] (count), or null: no temperature volume
  float support_radius = 0;            // [m] h
};

// Running sums per voxel, index = (k * ny + j) * nx + i.
struct SplatSums {
  float* density = nullptr;             // [-] (nx * ny * nz) sum_j (1 - r^2/h^2)^2
  float* temperature = nullptr;         // [degC] (nx * ny * nz) sum_j T_j (1 - (r^2/h^2)^2)
  float* temperature_weight = nullptr;  // [-] (nx * ny * nz) sum_j (1 - (r^2/h^2)^2)
};

// (2.34) D(r) = D_0 (1 - (r/h)^2)^2 for r <= h, as a function of q = r^2 / h^2, with D_0 = 1
// (normalised in finalise_voxel).
// A select, not a branch, so that rows of voxels vectorise.
GS_HD GS_INLINE float density_weight_2_34(float q) {
  const float a = q < 1.0f ? 1.0f - q : 0.0f;
  return a * a;
}

// (2.37) T(r) = T_j (1 - (r^2/h^2)^2) for r <= h: the weight that multiplies T_j, q = r^2 / h^2,
// written (1 - q)(1 + q) with the first factor clamped at 0 beyond h.
GS_HD GS_INLINE float temperature_weight_2_37(float q) {
  return (q < 1.0f ? 1.0f - q : 0.0f) * (1.0f + q);
}

// How a contribution lands in a voxel where one thread owns it (the CPU's slice per thread); a CUDA
// kernel over (particle, slice) passes an atomic add instead.
struct PlainAdd {
  GS_HD void operator()(float* sum, float value) const { *sum += value; }
};

// One row of voxels i0..i1 (pointers already offset to the row); `dx0` is voxel i0's x offset from
// the particle, `s2` the squared distance in the other two axes. Restrict lets the loop vectorise.
template <typename Add>
GS_HD GS_INLINE void splat_row(float* __restrict__ density, float* __restrict__ temperature,
                               float* __restrict__ weight, int i0, int i1, float dx0, float voxel,
                               float s2, float inv_h2, float celsius, Add add) {
  for (int i = i0; i <= i1; ++i) {
    const float dx = dx0 + float(i - i0) * voxel;
    const float q = (s2 + dx * dx) * inv_h2;
    add(density + i, density_weight_2_34(q));
    const float w = temperature_weight_2_37(q);
    add(temperature + i, celsius * w);
    add(weight + i, w);
  }
}

// The same row without a temperature volume.
template <typename Add>
GS_HD GS_INLINE void splat_row_density(float* __restrict__ density, int i0, int i1, float dx0,
                                       float voxel, float s2, float inv_h2, Add add) {
  for (int i = i0; i <= i1; ++i) {
    const float dx = dx0 + float(i - i0) * voxel;
    add(density + i, density_weight_2_34((s2 + dx * dx) * inv_h2));
  }
}

// Adds particle p's contributions to the voxels of slice k. On the CPU each voxel of a slice is
// written by the thread that owns the slice, in particle order, so sums are the same for any thread
// count.
template <typename Add = PlainAdd>
GS_HD GS_INLINE void splat_particle_slice(const VolumeGrid& g, const SplatParticles& in, int p,
                                          int k, const SplatSums& out, Add add = Add{}) {
  const float h2 = in.support_radius * in.support_radius, inv_h2 = 1.0f / h2;
  const float* x = in.position + 3 * p;
  const float dz = g.origin[2] + (k + 0.5f) * g.voxel - x[2];
  if (dz * dz >= h2) return;
  const float ry = std::sqrt(h2 - dz * dz);
  // Only voxels whose centres lie within the support: j0..j1 here, i0..i1 per row below.
  const int j0 =
      max_int(0, static_cast<int>(std::ceil((x[1] - ry - g.origin[1]) / g.voxel - 0.5f)));
  const int j1 =
      min_int(g.ny - 1, static_cast<int>(std::floor((x[1] + ry - g.origin[1]) / g.voxel - 0.5f)));
  const float celsius = in.temperature != nullptr ? in.temperature[p] : 0.0f;
  for (int j = j0; j <= j1; ++j) {
    const float dy = g.origin[1] + (j + 0.5f) * g.voxel - x[1];
    const float s2 = dz * dz + dy * dy;
    if (s2 >= h2) continue;
    const float rx = std::sqrt(h2 - s2);
    const int i0 =
        max_int(0, static_cast<int>(std::ceil((x[0] - rx - g.origin[0]) / g.voxel - 0.5f)));
    const int i1 =
        min_int(g.nx - 1, static_cast<int>(std::floor((x[0] + rx - g.origin[0]) / g.voxel - 0.5f)));
    const int row = (k * g.ny + j) * g.nx;
    const float dx0 = g.origin[0] + (i0 + 0.5f) * g.voxel - x[0];
    if (in.temperature != nullptr)
      splat_row(out.density + row, out.temperature + row, out.temperature_weight + row, i0, i1, dx0,
                g.voxel, s2, inv_h2, celsius, add);
    else
      splat_row_density(out.density + row, i0, i1, dx0, g.voxel, s2, inv_h2, add);
  }
}

// The texel the shader samples, from one voxel's sums: density normalised by `density_scale` (so a
// full lattice at rest spacing reads 1 inside), and the weighted-average temperature sum T w / sum
// w (a colour needs the temperature, not the weighted sum 2.37 defines; 0 where no particle
// reaches).
GS_HD GS_INLINE void texel_from_sums(float density_sum, float temperature_sum, float weight_sum,
                                     float density_scale,
                                     float* texel /* [-, degC] (2) density, temperature */) {
  texel[0] = density_sum * density_scale;
  texel[1] = weight_sum > 0.0f ? temperature_sum / weight_sum : 0.0f;
}

// Writes voxel v of the texture from the CPU's running sums.
GS_HD GS_INLINE void finalise_voxel(int v, float density_scale, const SplatSums& sums,
                                    float* texel /* [-, degC] (n * 2) density, temperature */) {
  const bool heat = sums.temperature_weight != nullptr;
  texel_from_sums(sums.density[v], heat ? sums.temperature[v] : 0.0f,
                  heat ? sums.temperature_weight[v] : 0.0f, density_scale, texel + 2 * v);
}

}  // namespace gs::render

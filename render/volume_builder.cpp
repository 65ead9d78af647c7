#include "render/volume_builder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/glow_planck.h"

namespace gs::render {

VolumeGrid fit_volume_grid(const ParticlesView& p, int resolution) {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int i = 0; i < p.count; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double x = p.position[3 * i + a];
      if (!std::isfinite(x))
        throw RunError("render: particle " + std::to_string(i) + " has a non-finite position");
      lo[a] = i == 0 ? x : std::min(lo[a], x);
      hi[a] = i == 0 ? x : std::max(hi[a], x);
    }
  }
  return fit_volume_grid_to_box(lo, hi, p.support_radius, resolution);
}

double density_kernel_volume(double h) {
  return 32.0 * kPi * h * h * h / 105.0;
}

double density_scale(double h, double spacing) {
  return spacing * spacing * spacing / density_kernel_volume(h);
}

void build_volume(const ParticlesView& p, int resolution, Volume& out) {
  if (!(p.support_radius > 0) || !(p.spacing > 0))
    throw RunError(
        "render: ParticlesView needs support_radius (h) and spacing (the body's lattice "
        "spacing) > 0, got h = " +
        std::to_string(p.support_radius) + " m, spacing = " + std::to_string(p.spacing) + " m");
  out.grid = fit_volume_grid(p, resolution);
  const VolumeGrid& g = out.grid;
  const int n = g.nx * g.ny * g.nz;
  const bool with_temperature = p.temperature != nullptr;
  out.density_sum.assign(n, 0.0f);
  out.temperature_sum.assign(with_temperature ? n : 0, 0.0f);
  out.temperature_weight.assign(with_temperature ? n : 0, 0.0f);
  out.texels.resize(2 * static_cast<std::size_t>(n));
  const SplatParticles in{p.count, p.position, p.temperature, static_cast<float>(p.support_radius)};
  const SplatSums sums{out.density_sum.data(),
                       with_temperature ? out.temperature_sum.data() : nullptr,
                       with_temperature ? out.temperature_weight.data() : nullptr};
  // One slice per task: a voxel is only ever written by its slice's thread, in particle order.
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < p.count; ++i) splat_particle_slice(g, in, i, k, sums);
  const float scale = static_cast<float>(density_scale(p.support_radius, p.spacing));
  float* texels = out.texels.data();
#pragma omp parallel for schedule(static)
  for (int v = 0; v < n; ++v) finalise_voxel(v, scale, sums, texels);
}

VoxelBox active_box(const Volume& volume, float threshold) {
  const VolumeGrid& g = volume.grid;
  VoxelBox box;
  bool any = false;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (volume.texels[2 * ((std::size_t(k) * g.ny + j) * g.nx + i)] < threshold) continue;
        const int v[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          box.lo[a] = any ? std::min(box.lo[a], v[a]) : v[a];
          box.hi[a] = any ? std::max(box.hi[a], v[a]) : v[a];
        }
        any = true;
      }
  return any ? grow_active_box(box, g) : VoxelBox{};
}

VoxelBox grow_active_box(const VoxelBox& reached, const VolumeGrid& g) {
  if (reached.empty()) return VoxelBox{};
  const int n[3] = {g.nx, g.ny, g.nz};
  VoxelBox box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = std::max(0, reached.lo[a] - 1);
    box.hi[a] = std::min(n[a] - 1, reached.hi[a] + 1);
  }
  return box;
}

}  // namespace gs::render

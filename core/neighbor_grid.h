// Uniform neighbour grid over the bounded domain (SPEC.md 2.3). Particles are reordered in cell
// order every step by a counting sort (count -> exclusive prefix sum with a guard entry ->
// scatter), so each cell's particles are one contiguous range; within a cell they are in ascending
// id, which makes the order a function of positions and ids alone (snapshots restore bit for bit).
// Each step also stores every particle's neighbours (NeighborView) so the later passes loop over
// ~30 neighbours instead of ~200 grid candidates; a particle with more than `capacity` neighbours
// falls back to the grid scan, which visits the same neighbours in the same order. A list holds
// at most capacity - 1 neighbours: its last entry takes the writes past the end.
// Cell edge is h (1 + 1e-4), the margin keeping float rounding of cell coordinates from pushing a
// neighbour two cells away; a domain needing more than kMaxGridCells cells gets larger cells
// (still >= h, so the 27 surrounding cells still hold every neighbour). Particles outside the
// domain are clamped into the border cells; clamping keeps neighbours in adjacent cells.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/gs_hd.h"
#include "core/particle_state.h"
#include "core/vec3.h"

namespace gs {

inline constexpr long long kMaxGridCells = 1ll << 22;
// List entries per particle: at rest a particle has 27 neighbours within h = 2 spacings (itself
// included); 64 leaves room for strong compression before the grid fallback.
inline constexpr int kNeighborCapacity = 64;

template <typename Real>
struct GridView {
  Real ox = 0, oy = 0, oz = 0;      // [m] grid origin (domain minimum)
  Real inv_cell = 0;                // [1/m] 1 / cell edge
  int nx = 1, ny = 1, nz = 1;       // [-] cells per axis
  Real h2 = 0;                      // [m^2] support radius squared: neighbours have r^2 < h2
  const int* cell_start = nullptr;  // [-] (nx*ny*nz + 1) first sorted slot of each cell; guard = n

  GS_HD int cells() const { return nx * ny * nz; }
};

// Grid geometry for a domain and support radius h (cell_start left null). Host only.
template <typename Real>
GridView<Real> make_grid(const Vec3d& domain_min, const Vec3d& domain_max, double h) {
  const Vec3d size = domain_max - domain_min;
  double edge = h * (1 + 1e-4);
  auto count = [&](double e, double len) {
    return len > 0 ? static_cast<long long>(std::ceil(len / e)) : 1ll;
  };
  while (std::max(count(edge, size.x), 1ll) * std::max(count(edge, size.y), 1ll) *
             std::max(count(edge, size.z), 1ll) >
         kMaxGridCells)
    edge *= 1.25;
  GridView<Real> g;
  g.ox = static_cast<Real>(domain_min.x);
  g.oy = static_cast<Real>(domain_min.y);
  g.oz = static_cast<Real>(domain_min.z);
  g.inv_cell = static_cast<Real>(1.0 / edge);
  g.nx = static_cast<int>(std::max(count(edge, size.x), 1ll));
  g.ny = static_cast<int>(std::max(count(edge, size.y), 1ll));
  g.nz = static_cast<int>(std::max(count(edge, size.z), 1ll));
  g.h2 = static_cast<Real>(h * h);
  return g;
}

template <typename Real>
GS_HD GS_INLINE int grid_coord(Real v, Real origin, Real inv_cell, int cells) {
  const Real c = std::floor((v - origin) * inv_cell);
  if (!(c > Real(0))) return 0;  // also catches NaN
  return c < Real(cells - 1) ? static_cast<int>(c) : cells - 1;
}

template <typename Real>
GS_HD GS_INLINE int cell_index(const GridView<Real>& g, Real x, Real y, Real z) {
  const int ix = grid_coord(x, g.ox, g.inv_cell, g.nx);
  const int iy = grid_coord(y, g.oy, g.inv_cell, g.ny);
  const int iz = grid_coord(z, g.oz, g.inv_cell, g.nz);
  return (iz * g.ny + iy) * g.nx + ix;
}

// Distance from v to the slab of cell c along one axis (0 inside it).
template <typename Real>
GS_HD GS_INLINE Real slab_distance(Real v, Real origin, Real edge, int c) {
  const Real lo = origin + edge * Real(c);
  const Real d = v < lo ? lo - v : v - (lo + edge);
  return d > Real(0) ? d : Real(0);
}

// Calls rows(begin, end) for each contiguous range of sorted slots that can hold a neighbour of a
// particle at (x, y, z): per (z, y) row of the 3 x 3 x 3 block, the x cells whose box lies within
// h (plus 0.1 % so rounding of cell coordinates never drops one). Skipping the corner cells out of
// reach saves about a quarter of the candidates.
template <typename Real, typename Rows>
GS_HD GS_INLINE void for_each_candidate_row(const GridView<Real>& g, Real x, Real y, Real z,
                                            Rows&& rows) {
  const int ix = grid_coord(x, g.ox, g.inv_cell, g.nx);
  const int iy = grid_coord(y, g.oy, g.inv_cell, g.ny);
  const int iz = grid_coord(z, g.oz, g.inv_cell, g.nz);
  const Real edge = Real(1) / g.inv_cell, reach2 = g.h2 * Real(1.001);
  const Real left = slab_distance(x, g.ox, edge, ix - 1),
             right = slab_distance(x, g.ox, edge, ix + 1);
  for (int cz = (iz > 0 ? iz - 1 : 0); cz <= (iz < g.nz - 1 ? iz + 1 : g.nz - 1); ++cz) {
    const Real dz = cz == iz ? Real(0) : slab_distance(z, g.oz, edge, cz);
    for (int cy = (iy > 0 ? iy - 1 : 0); cy <= (iy < g.ny - 1 ? iy + 1 : g.ny - 1); ++cy) {
      const Real dy = cy == iy ? Real(0) : slab_distance(y, g.oy, edge, cy);
      const Real budget = reach2 - dz * dz - dy * dy;
      if (!(budget > Real(0))) continue;
      const int x0 = (ix > 0 && left * left < budget) ? ix - 1 : ix;
      const int x1 = (ix < g.nx - 1 && right * right < budget) ? ix + 1 : ix;
      const int row = (cz * g.ny + cy) * g.nx;
      rows(g.cell_start[row + x0], g.cell_start[row + x1 + 1]);
    }
  }
}

// Calls fn(j, dx, dy, dz, r2) for every j with r2 = |r_i - r_j|^2 < h^2, INCLUDING j == i (r2 = 0),
// with (dx, dy, dz) = r_i - r_j. Order: z rows, then y rows, then ascending sorted slot; each
// (z, y) row of up to three cells is one contiguous slot range. The particles must be in the cell
// order the grid was built from.
template <typename Real, typename Fn>
GS_HD GS_INLINE void for_each_neighbor(const GridView<Real>& g, const ParticleView<Real>& p, int i,
                                       Fn&& fn) {
  const Real xi = p.x[i], yi = p.y[i], zi = p.z[i], h2 = g.h2;
  for_each_candidate_row(g, xi, yi, zi, [&](int begin, int end) {
    for (int j = begin; j < end; ++j) {
      const Real dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
      const Real r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < h2) fn(j, dx, dy, dz, r2);
    }
  });
}

// Neighbour lists in the same order as for_each_neighbor(GridView...): neighbour k of slot i is
// list[i * row_stride + k * col_stride] (CPU: row_stride = capacity, col_stride = 1; a GPU may
// use row_stride = 1, col_stride = n for coalesced reads).
template <typename Real>
struct NeighborView {
  GridView<Real> grid;
  int* list = nullptr;   // [-] (n * capacity) neighbour slots
  int* count = nullptr;  // [-] (n) neighbours of each slot, itself included; >= capacity: grid
  int capacity = 0;      // [-] list entries per particle
  int row_stride = 0, col_stride = 1;
};

// Same contract as the grid version, from the stored list (or the grid past capacity).
template <typename Real, typename Fn>
GS_HD GS_INLINE void for_each_neighbor(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                                       int i, Fn&& fn) {
  const int count = nb.count[i];
  if (count >= nb.capacity) {
    for_each_neighbor(nb.grid, p, i, fn);
    return;
  }
  const int* const row = nb.list + static_cast<long long>(i) * nb.row_stride;
  const Real xi = p.x[i], yi = p.y[i], zi = p.z[i];
  for (int k = 0; k < count; ++k) {
    const int j = row[static_cast<long long>(k) * nb.col_stride];
    const Real dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
    fn(j, dx, dy, dz, dx * dx + dy * dy + dz * dz);
  }
}

}  // namespace gs

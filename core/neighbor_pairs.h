// Host-side walk over every neighbour pair (r < h) of a particle set in any order, on a grid built
// fresh from the current positions: for statistics (pair count) and connectivity checks.
#pragma once

#include <vector>

#include "core/neighbor_grid.h"
#include "core/particle_state.h"

namespace gs {

// Calls fn(i, j) once per unordered pair i != j of slots of p with |r_i - r_j| < h; `geometry` is a
// grid from make_grid (its cell_start is ignored).
template <typename Real, typename Fn>
void for_each_pair(const ParticleView<Real>& p, GridView<Real> geometry, Fn&& fn) {
  const int n = p.n;
  std::vector<int> start(static_cast<std::size_t>(geometry.cells()) + 1, 0), cell(n), slot(n);
  for (int i = 0; i < n; ++i) {
    cell[i] = cell_index(geometry, p.x[i], p.y[i], p.z[i]);
    ++start[cell[i] + 1];
  }
  for (int c = 0; c < geometry.cells(); ++c) start[c + 1] += start[c];
  std::vector<int> cursor(start.begin(), start.end() - 1);
  for (int i = 0; i < n; ++i) slot[cursor[cell[i]]++] = i;
  std::vector<Real> x(n), y(n), z(n);
  for (int k = 0; k < n; ++k) {
    x[k] = p.x[slot[k]];
    y[k] = p.y[slot[k]];
    z[k] = p.z[slot[k]];
  }
  ParticleView<Real> sorted;
  sorted.n = n;
  sorted.x = x.data();
  sorted.y = y.data();
  sorted.z = z.data();
  geometry.cell_start = start.data();
  for (int k = 0; k < n; ++k)
    for_each_neighbor(geometry, sorted, k, [&](int j, Real, Real, Real, Real) {
      if (j > k) fn(slot[k], slot[j]);
    });
}

template <typename Real>
long long count_neighbor_pairs(const ParticleView<Real>& p, const GridView<Real>& geometry) {
  long long pairs = 0;
  for_each_pair(p, geometry, [&](int, int) { ++pairs; });
  return pairs;
}

}  // namespace gs

// The neighbour loops of one particle split over a group of lanes (threads) that share it. A few
// thousand particles give a GPU too few threads to hide its memory latency when each walks its
// ~30 neighbours alone; with G lanes per particle, lane r takes list entries r, r + G, r + 2G, ...
// and the group adds up the lanes' partial sums. Only the order of the additions changes: a group
// of one lane (OneLane, what every executor without groups gets) runs the scalar loop exactly.
// An executor may offer groups of its own (GroupExecutor, core/executor.h: the GPU's warp lane
// groups, core/cuda/warp_lane_group.h); all lanes of a group run the same loops.
#pragma once

#include <concepts>

#include "core/gs_hd.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"

namespace gs {

// A group of lanes sharing one particle (or one rigid piece): `size` lanes (a power of two), this
// one `rank`; sum(v): the group's total of v, the same bits on every lane; sum_each(v, k) and
// max_each(v, k): the same for each of v[0 .. k - 1] (k <= kGroupValuesMax), in one exchange;
// min(v): the group's smallest int; kept_below(keep, &total): how many lanes below this one keep,
// and in total how many of the group keep; sync(): makes the group's global writes visible to the
// whole group. Every lane must reach every one of these calls.
template <typename G>
concept LaneGroup = requires(const G g, bool keep, int* total, double* values) {
  { g.size } -> std::convertible_to<int>;
  { g.rank } -> std::convertible_to<int>;
  { g.sum(1.0f) } -> std::same_as<float>;
  { g.sum(1.0) } -> std::same_as<double>;
  g.sum_each(values, 1);
  g.max_each(values, 1);
  { g.min(1) } -> std::same_as<int>;
  { g.kept_below(keep, total) } -> std::same_as<int>;
  g.sync();
};
// The most values one sum_each or max_each takes.
inline constexpr int kGroupValuesMax = 12;

// The group of one lane: the scalar loops.
struct OneLane {
  static constexpr int size = 1;
  static constexpr int rank = 0;

  template <typename T>
  GS_HD T sum(T v) const {
    return v;
  }
  GS_HD void sum_each(double*, int) const {}
  GS_HD void max_each(double*, int) const {}
  GS_HD int min(int v) const { return v; }
  GS_HD int kept_below(bool keep, int* total) const {
    *total = keep ? 1 : 0;
    return 0;
  }
  GS_HD void sync() const {}
};
static_assert(LaneGroup<OneLane>);

// Stores the neighbours of slot i (itself included) in for_each_neighbor order, and their count.
// A group tests `size` consecutive candidates per round, one per lane, and stores the kept ones in
// candidate order, so its list is the one-lane list entry for entry.
template <typename Real, LaneGroup G>
GS_HD GS_INLINE void build_neighbor_list_group(const NeighborView<Real>& nb,
                                               const ParticleView<Real>& p, int i, G g) {
  int* const out = nb.list + static_cast<long long>(i) * nb.row_stride;
  const int last = nb.capacity - 1, stride = nb.col_stride, rank = g.rank;
  const Real* const px = p.x;
  const Real* const py = p.y;
  const Real* const pz = p.z;
  const Real xi = px[i], yi = py[i], zi = pz[i], h2 = nb.grid.h2;
  int count = 0;
  for_each_candidate_row(nb.grid, xi, yi, zi, [&](int begin, int end) {
    for (int j0 = begin; j0 < end; j0 += g.size) {
      const int j = j0 + rank;
      bool keep = false;
      if (j < end) {
        const Real dx = xi - px[j], dy = yi - py[j], dz = zi - pz[j];
        keep = dx * dx + dy * dy + dz * dz < h2;
      }
      int kept = 0;
      const int k = count + g.kept_below(keep, &kept);
      if (keep) out[static_cast<long long>(k < last ? k : last) * stride] = j;
      count += kept;
    }
  });
  if (rank == 0) nb.count[i] = count;
}

// for_each_neighbor(NeighborView...) over this lane's share of the neighbours: list entries rank,
// rank + size, ..., or past capacity the same share of each row's grid candidates.
template <typename Real, LaneGroup G, typename Fn>
GS_HD GS_INLINE void for_each_neighbor_group(const NeighborView<Real>& nb,
                                             const ParticleView<Real>& p, int i, G g, Fn&& fn) {
  const int count = nb.count[i];
  const Real xi = p.x[i], yi = p.y[i], zi = p.z[i];
  if (count >= nb.capacity) {
    const Real h2 = nb.grid.h2;
    for_each_candidate_row(nb.grid, xi, yi, zi, [&](int begin, int end) {
      for (int j = begin + g.rank; j < end; j += g.size) {
        const Real dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
        const Real r2 = dx * dx + dy * dy + dz * dz;
        if (r2 < h2) fn(j, dx, dy, dz, r2);
      }
    });
    return;
  }
  const int* const row = nb.list + static_cast<long long>(i) * nb.row_stride;
  for (int k = g.rank; k < count; k += g.size) {
    const int j = row[static_cast<long long>(k) * nb.col_stride];
    const Real dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
    fn(j, dx, dy, dz, dx * dx + dy * dy + dz * dz);
  }
}

}  // namespace gs

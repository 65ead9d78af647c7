// The neighbour loops of one particle split over a group of lanes (threads) that share it. A few
// thousand particles give a GPU too few threads to hide its memory latency when each walks its
// ~30 neighbours alone; with G lanes per particle, lane r takes list entries r, r + G, r + 2G, ...
// and the group adds up the lanes' partial sums. Only the order of the additions changes: a group
// of one lane (what every executor without groups gets) runs the scalar loop exactly.
// An executor may offer exec.parallel_for_groups(label, n, fn) (GroupExecutor, core/executor.h):
// fn(i, LaneGroup) for every particle i, the executor choosing the group size; all lanes of a group
// run the same loops.
#pragma once

#include "core/gs_hd.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"

namespace gs {

// Lanes (threads) rank = 0 .. size - 1 of a warp sharing one particle: lanes first .. first + size
// - 1 of their warp, `mask` their bits. Sums are butterfly shuffles, so every lane of the group
// ends with the same bits (each step adds the same two values, and float addition commutes
// exactly). On the host a group is always the one lane it is built with.
struct LaneGroup {
  int size = 1;  // [-] a power of two up to 32
  int rank = 0;
  int first = 0;
  unsigned mask = 1;

  template <typename T>
  GS_HD T sum(T v) const {
#if defined(__CUDA_ARCH__)
    for (int offset = size / 2; offset > 0; offset /= 2)
      v += __shfl_xor_sync(mask, v, offset, size);
#endif
    return v;
  }
  // How many lanes below this one keep, and in *total how many of the group keep.
  GS_HD int kept_below(bool keep, int* total) const {
#if defined(__CUDA_ARCH__)
    if (size > 1) {
      const unsigned kept = __ballot_sync(mask, keep) >> first;
      *total = __popc(kept);
      return __popc(kept & ((1u << rank) - 1));
    }
#endif
    *total = keep ? 1 : 0;
    return 0;
  }
  // Makes the group's global writes visible to the whole group.
  GS_HD void sync() const {
#if defined(__CUDA_ARCH__)
    if (size > 1) __syncwarp(mask);
#endif
  }
};

// Stores the neighbours of slot i (itself included) in for_each_neighbor order, and their count.
// A group tests `size` consecutive candidates per round, one per lane, and stores the kept ones in
// candidate order, so its list is the one-lane list entry for entry.
template <typename Real>
GS_HD GS_INLINE void build_neighbor_list_group(const NeighborView<Real>& nb,
                                               const ParticleView<Real>& p, int i, LaneGroup g) {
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
template <typename Real, typename Fn>
GS_HD GS_INLINE void for_each_neighbor_group(const NeighborView<Real>& nb,
                                             const ParticleView<Real>& p, int i, LaneGroup g,
                                             Fn&& fn) {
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

// Host only: the neighbour loop over SIMD lanes, for an executor that offers them (Exec::Lanes, the
// CPU). W consecutive particles share one vector of type V (lane mask type M); each lane walks its
// own list in list order, so each lane's sums take the same operations in the same order as the
// scalar loop (for_each_neighbor) and round the same: the results are bit-identical. The vector
// types come from the executor: this header only names them as template parameters.
#pragma once

#include <cstdint>
#include <cstring>
#include <utility>

#include "core/neighbor_grid.h"
#include "core/particle_state.h"

namespace gs {

// Whether the executor offers SIMD lanes (Exec::Lanes<Real>: `value` and `mask` vector types,
// `width`, and bits / store8): the neighbour passes then run their lane forms.
template <typename Real, typename Exec>
inline constexpr bool kHasLanes = requires {
  typename Exec::template Lanes<Real>;
};

// The lanes of V from a[j[0]], a[j[1]], ...: one brace list, which the compiler builds in
// registers (lane-by-lane stores through memory would stall on store forwarding).
template <typename V, typename Real, int... L>
[[gnu::always_inline]] inline V gather(const Real* a, const int* j,
                                       std::integer_sequence<int, L...>) {
  return V{a[j[L]]...};
}

template <typename V, int W, typename Real>
[[gnu::always_inline]] inline V gather(const Real* a, const int* j) {
  return gather<V>(a, j, std::make_integer_sequence<int, W>{});
}

// For each mask of 8 candidates: the positions of its set bits in ascending order and their number,
// so the kept candidates of a group are stored without a branch.
struct LeftPackTable {
  std::uint8_t offset[256][8];
  std::uint8_t count[256];
};
constexpr LeftPackTable make_left_pack_table() {
  LeftPackTable t{};
  for (int mask = 0; mask < 256; ++mask) {
    int c = 0;
    for (int q = 0; q < 8; ++q)
      if (mask & (1 << q)) t.offset[mask][c++] = static_cast<std::uint8_t>(q);
    t.count[mask] = static_cast<std::uint8_t>(c);
  }
  return t;
}
inline constexpr LeftPackTable kLeftPack = make_left_pack_table();

// build_neighbor_list (same list, same order) testing 8 contiguous candidates at a time with the
// lane vectors of L (L::bits: one bit per lane of a mask), then storing the kept ones by kLeftPack
// (L::store8: 8 list entries from a base and 8 byte offsets; those past the count are overwritten
// or never read): no loop of varying length per row, no store per rejected candidate. A group that
// could pass the end of the arrays or of the list takes the scalar test; a column stride other
// than 1 takes build_neighbor_list.
template <typename Real, typename L>
void build_neighbor_list_lanes(const NeighborView<Real>& nb, const ParticleView<Real>& p, int i) {
  using V = typename L::value;
  using M = typename L::mask;
  constexpr int W = L::width, kGroup = 8;
  static_assert(kGroup % W == 0);
  if (nb.col_stride != 1) return build_neighbor_list(nb, p, i);
  int* const out = nb.list + static_cast<long long>(i) * nb.row_stride;
  const int last = nb.capacity - 1, n = p.n;
  const Real* const px = p.x;
  const Real* const py = p.y;
  const Real* const pz = p.z;
  const Real xi = px[i], yi = py[i], zi = pz[i], h2 = nb.grid.h2;
  int count = 0;
  for_each_candidate_row(nb.grid, xi, yi, zi, [&](int begin, int end) {
    // Locals, not the captures: the list stores could alias those and force a reload per group.
    int c = count;
    int* const o = out;
    const V x0 = V{} + xi, y0 = V{} + yi, z0 = V{} + zi, r2max = V{} + h2;
    for (int j0 = begin; j0 < end; j0 += kGroup) {
      const int m = end - j0 < kGroup ? end - j0 : kGroup;
      if (j0 + kGroup <= n && c + kGroup <= last) {
        unsigned bits = 0;
        for (int v = 0; v < kGroup; v += W) {
          V x, y, z;
          std::memcpy(&x, px + j0 + v, sizeof(V));
          std::memcpy(&y, py + j0 + v, sizeof(V));
          std::memcpy(&z, pz + j0 + v, sizeof(V));
          const V dx = x0 - x, dy = y0 - y, dz = z0 - z;
          bits |= static_cast<unsigned>(L::bits(M(dx * dx + dy * dy + dz * dz < r2max))) << v;
        }
        bits &= (1u << m) - 1;
        L::store8(o + c, j0, kLeftPack.offset[bits]);
        c += kLeftPack.count[bits];
      } else {
        for (int k = j0; k < j0 + m; ++k) {
          const Real dx = xi - px[k], dy = yi - py[k], dz = zi - pz[k];
          o[c < last ? c : last] = k;
          c += dx * dx + dy * dy + dz * dz < h2 ? 1 : 0;
        }
      }
    }
    count = c;
  });
  nb.count[i] = count;
}

// Particles i0 .. i0 + W - 1, one per lane.
template <int W>
struct LaneBlock {
  int slot[W];   // particle of each lane; past n the last particle again (computed, not stored)
  int count[W];  // its list length; 0 when the list overflowed (the caller does it alone)
  int lanes;     // lanes below n
};

template <int W, typename Real>
LaneBlock<W> lane_block(const NeighborView<Real>& nb, int n, int i0) {
  LaneBlock<W> b;
  b.lanes = n - i0 < W ? n - i0 : W;
  for (int l = 0; l < W; ++l) {
    const int i = l < b.lanes ? i0 + l : n - 1;
    b.slot[l] = i;
    b.count[l] = nb.count[i] < nb.capacity ? nb.count[i] : 0;
  }
  return b;
}

// Calls fn(j, keep, dx, dy, dz, r2) for k = 0, 1, ... up to the longest list of the block: j[l] is
// neighbour k of lane l, (dx, dy, dz) = r_i - r_j and r2 = |.|^2 per lane, and `keep` is `true`
// while every lane has a neighbour k, then the mask of the lanes that do (the others see
// themselves, j = i, and must keep their sums by the mask).
template <typename Real, typename V, typename M, int W, typename Fn>
[[gnu::always_inline]] inline void for_each_neighbor_lanes(const NeighborView<Real>& nb,
                                                           const ParticleView<Real>& p,
                                                           const LaneBlock<W>& b, Fn&& fn) {
  const int* row[W];
  int most = 0, least = nb.capacity;
  M count{};
  for (int l = 0; l < W; ++l) {
    row[l] = nb.list + static_cast<long long>(b.slot[l]) * nb.row_stride;
    most = b.count[l] > most ? b.count[l] : most;
    least = b.count[l] < least ? b.count[l] : least;
    count[l] = b.count[l];
  }
  const V xi = gather<V, W>(p.x, b.slot), yi = gather<V, W>(p.y, b.slot),
          zi = gather<V, W>(p.z, b.slot);
  const long long cs = nb.col_stride;
  int j[W];
  auto visit = [&](auto keep) __attribute__((always_inline)) {
    const V dx = xi - gather<V, W>(p.x, j), dy = yi - gather<V, W>(p.y, j),
            dz = zi - gather<V, W>(p.z, j);
    fn(static_cast<const int*>(j), keep, dx, dy, dz, dx * dx + dy * dy + dz * dz);
  };
  for (int k = 0; k < least; ++k) {
    for (int l = 0; l < W; ++l) j[l] = row[l][k * cs];
    visit(true);
  }
  for (int k = least; k < most; ++k) {
    for (int l = 0; l < W; ++l) j[l] = k < b.count[l] ? row[l][k * cs] : b.slot[l];
    visit(M(k < count));
  }
}

}  // namespace gs

// Host only: the neighbour loop over SIMD lanes, for an executor that offers them (Exec::Lanes, the
// CPU). W consecutive particles share one vector of type V (lane mask type M); each lane walks its
// own list in list order, so each lane's sums take the same operations in the same order as the
// scalar loop (for_each_neighbor) and round the same: the results are bit-identical. The vector
// types come from the executor: this header only names them as template parameters.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/particle_state.h"

namespace gs {

// The lanes of V from a[j[0]], a[j[1]], ...: one brace list, which the compiler builds in
// registers (lane-by-lane stores through memory would stall on store forwarding).
template <typename V, typename Real, int... L>
[[gnu::always_inline]] inline V lanes_of(const Real* a, const int* j,
                                         std::integer_sequence<int, L...>) {
  return V{a[j[L]]...};
}

template <typename V, int W, typename Real>
[[gnu::always_inline]] inline V lanes_of(const Real* a, const int* j) {
  return lanes_of<V>(a, j, std::make_integer_sequence<int, W>{});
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

// The lists of particles first .. end - 1 (at most L::width; build_neighbor_list_group: same lists,
// same order). A run of them in one cell shares that cell's rows: the 3 x 3 rows of 3 cells around
// it, without the corner culling of for_each_candidate_row (a culled cell holds no neighbour, so
// the lists stay the same). Each group of 8 contiguous candidates is loaded once and tested against
// every particle of the run with the lane vectors of L (L::bits: one bit per lane of a mask); the
// kept ones are stored by kLeftPack (L::store8: 8 list entries from a base and 8 byte offsets;
// those past the count are overwritten or never read): no loop of varying length per row, no store
// per rejected candidate. A group that could pass the end of the arrays or of a list takes the
// scalar test; a column stride other than 1 takes build_neighbor_list_group.
template <typename Real, typename L>
void build_neighbor_lists_lanes(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                                int first, int end) {
  using V = typename L::value;
  using M = typename L::mask;
  constexpr int W = L::width, kGroup = 8;
  static_assert(kGroup % W == 0);
  if (nb.col_stride != 1) {
    for (int i = first; i < end; ++i) build_neighbor_list_group(nb, p, i, OneLane{});
    return;
  }
  const GridView<Real> g = nb.grid;
  const int last = nb.capacity - 1, n = p.n;
  const Real* const px = p.x;
  const Real* const py = p.y;
  const Real* const pz = p.z;
  const V r2max = V{} + g.h2;
  int cell[W];
  for (int i = first; i < end; ++i) cell[i - first] = cell_index(g, px[i], py[i], pz[i]);
  for (int a = first, e; a < end; a = e) {
    for (e = a + 1; e < end && cell[e - first] == cell[a - first];) ++e;
    const int run = e - a;
    int count[W];
    V x0[W], y0[W], z0[W];
    for (int q = 0; q < run; ++q) {
      count[q] = 0;
      x0[q] = V{} + px[a + q];
      y0[q] = V{} + py[a + q];
      z0[q] = V{} + pz[a + q];
    }
    // Candidate k for run particle q, one at a time (writes clamped to the list's last entry).
    auto scalar = [&](int q, int k) {
      const Real dx = px[a + q] - px[k], dy = py[a + q] - py[k], dz = pz[a + q] - pz[k];
      int* const out = nb.list + static_cast<long long>(a + q) * nb.row_stride;
      out[count[q] < last ? count[q] : last] = k;
      count[q] += dx * dx + dy * dy + dz * dz < g.h2 ? 1 : 0;
    };
    const int ix = grid_coord(px[a], g.ox, g.inv_cell, g.nx);
    const int iy = grid_coord(py[a], g.oy, g.inv_cell, g.ny);
    const int iz = grid_coord(pz[a], g.oz, g.inv_cell, g.nz);
    const int x0c = ix > 0 ? ix - 1 : ix, x1c = ix < g.nx - 1 ? ix + 1 : ix;
    for (int cz = (iz > 0 ? iz - 1 : 0); cz <= (iz < g.nz - 1 ? iz + 1 : g.nz - 1); ++cz)
      for (int cy = (iy > 0 ? iy - 1 : 0); cy <= (iy < g.ny - 1 ? iy + 1 : g.ny - 1); ++cy) {
        const int row = (cz * g.ny + cy) * g.nx;
        const int begin = g.cell_start[row + x0c], stop = g.cell_start[row + x1c + 1];
        for (int j0 = begin; j0 < stop; j0 += kGroup) {
          const int m = stop - j0 < kGroup ? stop - j0 : kGroup;
          if (j0 + kGroup > n) {
            for (int q = 0; q < run; ++q)
              for (int k = j0; k < j0 + m; ++k) scalar(q, k);
            continue;
          }
          V x[kGroup / W], y[kGroup / W], z[kGroup / W];
          for (int v = 0; v < kGroup / W; ++v) {
            std::memcpy(&x[v], px + j0 + v * W, sizeof(V));
            std::memcpy(&y[v], py + j0 + v * W, sizeof(V));
            std::memcpy(&z[v], pz + j0 + v * W, sizeof(V));
          }
          for (int q = 0; q < run; ++q) {
            const int c = count[q];
            if (c + kGroup > last) {
              for (int k = j0; k < j0 + m; ++k) scalar(q, k);
              continue;
            }
            unsigned bits = 0;
            for (int v = 0; v < kGroup / W; ++v) {
              const V dx = x0[q] - x[v], dy = y0[q] - y[v], dz = z0[q] - z[v];
              bits |= static_cast<unsigned>(L::bits(M(dx * dx + dy * dy + dz * dz < r2max)))
                      << (v * W);
            }
            bits &= (1u << m) - 1;
            L::store8(nb.list + static_cast<long long>(a + q) * nb.row_stride + c, j0,
                      kLeftPack.offset[bits]);
            count[q] = c + kLeftPack.count[bits];
          }
        }
      }
    for (int q = 0; q < run; ++q) nb.count[a + q] = count[q];
  }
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

// Calls visit(j, keep) for k = 0, 1, ... up to the longest list of the block: j[l] is neighbour k
// of lane l, and `keep` is `true` while every lane has a neighbour k, then the mask (type M) of the
// lanes that do (the others see themselves, j = i, and must keep their sums by the mask).
template <typename M, int W, typename Real, typename Visit>
[[gnu::always_inline]] inline void for_each_neighbor_slot_lanes(const NeighborView<Real>& nb,
                                                                const LaneBlock<W>& b,
                                                                Visit&& visit) {
  const int* row[W];
  int most = 0, least = nb.capacity;
  M count{};
  for (int l = 0; l < W; ++l) {
    row[l] = nb.list + static_cast<long long>(b.slot[l]) * nb.row_stride;
    most = b.count[l] > most ? b.count[l] : most;
    least = b.count[l] < least ? b.count[l] : least;
    count[l] = b.count[l];
  }
  const long long cs = nb.col_stride;
  int j[W];
  for (int k = 0; k < least; ++k) {
    for (int l = 0; l < W; ++l) j[l] = row[l][k * cs];
    visit(static_cast<const int*>(j), true);
  }
  for (int k = least; k < most; ++k) {
    for (int l = 0; l < W; ++l) j[l] = k < b.count[l] ? row[l][k * cs] : b.slot[l];
    visit(static_cast<const int*>(j), M(k < count));
  }
}

// for_each_neighbor_slot_lanes, calling fn(j, keep, dx, dy, dz, r2) with (dx, dy, dz) = r_i - r_j
// and r2 = |.|^2 per lane.
template <typename Real, typename V, typename M, int W, typename Fn>
[[gnu::always_inline]] inline void for_each_neighbor_lanes(const NeighborView<Real>& nb,
                                                           const ParticleView<Real>& p,
                                                           const LaneBlock<W>& b, Fn&& fn) {
  const V xi = lanes_of<V, W>(p.x, b.slot), yi = lanes_of<V, W>(p.y, b.slot),
          zi = lanes_of<V, W>(p.z, b.slot);
  for_each_neighbor_slot_lanes<M>(
      nb, b, [&](const int* j, auto keep) __attribute__((always_inline)) {
        const V dx = xi - lanes_of<V, W>(p.x, j), dy = yi - lanes_of<V, W>(p.y, j),
                dz = zi - lanes_of<V, W>(p.z, j);
        fn(j, keep, dx, dy, dz, dx * dx + dy * dy + dz * dz);
      });
}

// What the colour and force passes read of every neighbour, copied by the density pass of the same
// step into one record of kRecordFields per particle (records[kRecordFields * i + field], in the
// executor's lane_scratch): the lane vectors of all of them are then one transposition of W
// records (Lanes::load_records) instead of W scalar loads per field. The records are a copy, so
// they hold only while no pass in between writes a recorded field (today the colour pass writes
// colour, temperature, viscosity and flags): a pass that changes positions, densities, pressures
// or velocities there (a viscosity solve) must rewrite the records (write_record) of the particles
// it changes. The force pass checks it (check_records), so a stale record stops the run instead of
// making the lanes (CPU) and the scalar loops (GPU) disagree.
namespace record {
enum : int { kX, kY, kZ, kDensity, kPressure, kVx, kVy, kVz };
}
inline constexpr int kRecordFields = 8;

// The recorded fields of particle i, in record order.
template <typename Real>
[[gnu::always_inline]] inline void record_fields(const ParticleView<Real>& p, int i, Real* r) {
  r[record::kX] = p.x[i];
  r[record::kY] = p.y[i];
  r[record::kZ] = p.z[i];
  r[record::kDensity] = p.density[i];
  r[record::kPressure] = p.pressure[i];
  r[record::kVx] = p.vx[i];
  r[record::kVy] = p.vy[i];
  r[record::kVz] = p.vz[i];
}

template <typename Real>
[[gnu::always_inline]] inline void write_record(const ParticleView<Real>& p, Real* records, int i) {
  record_fields(p, i, records + static_cast<long long>(i) * kRecordFields);
}

// Whether the record of particle i still holds its fields, bit for bit (a NaN equals itself).
template <typename Real>
[[gnu::always_inline]] inline bool record_current(const ParticleView<Real>& p, const Real* records,
                                                  int i) {
  Real now[kRecordFields];
  record_fields(p, i, now);
  return std::memcmp(now, records + static_cast<long long>(i) * kRecordFields, sizeof now) == 0;
}

// Stops the run when a record of block b's particles is stale (see above). Every particle is in
// one block, so checking each block's own particles checks every record a neighbour reads.
template <typename Real, int W>
inline void check_records(const ParticleView<Real>& p, const Real* records, const LaneBlock<W>& b) {
  for (int l = 0; l < b.lanes; ++l)
    if (!record_current(p, records, b.slot[l])) {
      std::fprintf(stderr,
                   "glasssim: internal error: the lane record of slot %d no longer holds its "
                   "particle: a pass after the density pass changed a recorded field without "
                   "write_record (core/cpu/neighbor_lanes.h)\n",
                   b.slot[l]);
      std::abort();
    }
}

// for_each_neighbor_lanes with the neighbours' records (L: the executor's Lanes<Real>): calls
// fn(j, keep, f, dx, dy, dz, r2) where f[field] is that field of neighbour j per lane.
template <typename L, typename Real, int W, typename Fn>
[[gnu::always_inline]] inline void for_each_neighbor_record_lanes(const NeighborView<Real>& nb,
                                                                  const ParticleView<Real>& p,
                                                                  const Real* records,
                                                                  const LaneBlock<W>& b, Fn&& fn) {
  using V = typename L::value;
  static_assert(kRecordFields == 8, "Lanes::load_records transposes records of 8 fields");
  const V xi = lanes_of<V, W>(p.x, b.slot), yi = lanes_of<V, W>(p.y, b.slot),
          zi = lanes_of<V, W>(p.z, b.slot);
  for_each_neighbor_slot_lanes<typename L::mask>(
      nb, b, [&](const int* j, auto keep) __attribute__((always_inline)) {
        V f[kRecordFields];
        L::load_records(records, j, f);
        const V dx = xi - f[record::kX], dy = yi - f[record::kY], dz = zi - f[record::kZ];
        fn(j, keep, static_cast<const V*>(f), dx, dy, dz, dx * dx + dy * dy + dz * dz);
      });
}

}  // namespace gs

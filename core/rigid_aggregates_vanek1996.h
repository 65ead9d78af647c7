// The coarse level of the implicit viscosity solve (core/viscosity_weiler2018.h): piecewise-rigid
// aggregates, the tentative prolongator of smoothed aggregation with rigid-body modes (Vanek,
// Mandel and Brezina 1996, "Algebraic multigrid by smoothed aggregation for second and fourth order
// elliptic problems", Computing 56:179-196), here unsmoothed, in a two-level additive
// preconditioner with the block-Jacobi smoother:  M^-1 = D^-1 + Z (Z^T A Z)^-1 Z^T.
//
// Why: at glass viscosities mu dt / (rho h^2) is 1e3 and more, so A = I - dt L is a stiff
// elastic-like operator whose rigid and near-rigid motions (a gather rocking on its rod, the
// softened top turning against the rest) have eigenvalues near 1 against ~1e4 at the particle
// scale: block Jacobi alone leaves CG ~150 iterations per step on pull-spike (16^3). An aggregate
// is the free particles of one coarse cell (`factor` neighbour-grid cells per axis; factor 2 is 4
// spacings at h = 2 spacings) and carries its 6 rigid motions u_i = t + w x (x_i - c), c the
// coarse cell's centre; they span the near-rigid motions, and Weiler's pair terms act along x_ij,
// so they vanish inside one aggregate's rigid motion and Z^T A Z needs only the pairs that cross
// aggregates. On pull-spike during the pull: 30 iterations against 155.
//
// Z^T A Z is dense (6 rows per aggregate, at most kMaxAggregates: a larger body takes coarser
// cells) and is inverted by Goodnight's sweep once every kRebuildSteps solves, and at the first
// solve after a restore or a restart point (Simulation::mark_restart_point, a dump), so that a
// resumed run repeats the run's preconditioners bit for bit. Between rebuilds each particle keeps
// its aggregate (by id) and the matrix is stale: a preconditioner need only be symmetric positive
// definite, so staleness costs iterations, not accuracy (28 -> 29 iterations after 24 steps on
// pull-spike). Particles prescribed in the current step take no coarse correction (their rows are
// the identity and their residual is zero), and a coarse unknown whose motion block Jacobi already
// damps right (one held by prescribed neighbours: a hot layer on a rigid base) is dropped
// (kCoarseKeep): in the additive form it would be corrected twice.
//
// Sums into aggregates run in slot order on executors without lane groups (the CPU: the same bits
// for any thread count): the restriction Z^T r of every CG iteration over each aggregate's own
// particles (grouped once per solve), the assembly as one serial loop. On a GPU they are atomics
// (rounding-level differences, as its reductions), the restriction fused into CG's residual pass.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/executor.h"
#include "core/gs_hd.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/vec3.h"

namespace gs {

inline constexpr int kMaxAggregates = 96;                  // coarse rows 6 x 96 = 576 at most
inline constexpr int kMaxCoarseDofs = 6 * kMaxAggregates;  // [-]
inline constexpr int kRebuildSteps = 32;                   // solves between rebuilds
// [-] Z^T A Z's diagonal is raised by this fraction before the sweep. An aggregate of collinear
// particles (a last layer or column in its cell) has 5 independent rigid motions, not 6: the sixth
// pivot is rounding noise (~m eps of the largest entries), which unregularised passed the drop
// test and wrecked the inverse (CG diverged on a 6^3 body at 1e6 Pa s). Measured, iterations per
// step mean / max on that body over 1 s and on pull-spike mid-pull: 1e-11: 49.9 / 97 and 32.1 /
// 133; 1e-9: 45.6 / 55 and 31.1 / 93; 1e-7: 44.7 / 48 and 29.9 / 60.
inline constexpr double kCoarseRegularization = 1e-7;
// [-] A coarse unknown is kept only where its energy in Z^T A Z is below this fraction of what
// block Jacobi sees of the same motion (sum_i u_i^T B_i u_i, B_i A's diagonal blocks), i.e. where
// the rigid motion leaves most of the couplings its particles' rows hold unstretched and block
// Jacobi overestimates it. A motion held by prescribed neighbours (a free layer on a rigid base at
// the freeze viscosity) has nearly all its energy in Z^T A Z too; block Jacobi already damps it
// right and an additive correction counts it twice (CG 40.6 iterations per step against block
// Jacobi's 27.6 on tools/rigid-cost's 32^3 cold body). 0.3, 0.5 and 0.7 all drop every unknown of
// that body (27.6) and none of its all-hot twin's (28.4, as keeping all); with 0.5 pull-spike's
// first 2300 steps take 31.5 iterations per step, as before.
inline constexpr double kCoarseKeep = 0.5;

// The coarse cells: `factor` neighbour-grid cells per axis.
struct CoarseGrid {
  double ox = 0, oy = 0, oz = 0;  // [m] origin (the neighbour grid's)
  double edge = 0;                // [m] coarse cell edge
  int nx = 1, ny = 1, nz = 1;     // [-] cells per axis
  GS_HD int cells() const { return nx * ny * nz; }
  GS_HD int cell_of(double x, double y, double z) const {
    const double inv = 1 / edge;
    return (grid_coord(z, oz, inv, nz) * ny + grid_coord(y, oy, inv, ny)) * nx +
           grid_coord(x, ox, inv, nx);
  }
  GS_HD Vec3<double> center(int c) const {
    const int ix = c % nx, iy = (c / nx) % ny, iz = c / (nx * ny);
    return {ox + (ix + 0.5) * edge, oy + (iy + 0.5) * edge, oz + (iz + 0.5) * edge};
  }
};

// The neighbour grid as a CoarseGrid of factor 1.
template <typename Real>
CoarseGrid fine_grid(const GridView<Real>& g) {
  return {double(g.ox), double(g.oy), double(g.oz), 1 / double(g.inv_cell), g.nx, g.ny, g.nz};
}

// The bounding box of the free particles.
struct FreeBox {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};  // [m]
};

// Cells of `factor` times the edge of `fine` over `box` (its lowest corner a cell corner: a body
// of 4k spacings makes k whole cells per axis), at most as many per axis as `fine` has.
inline CoarseGrid coarse_grid(const CoarseGrid& fine, const FreeBox& box, int factor) {
  CoarseGrid g;
  g.edge = factor * fine.edge;
  const auto cells = [&](int axis, int most) {
    const double n = std::ceil((box.hi[axis] - box.lo[axis]) / g.edge * (1 + 1e-12));
    return n < 1 ? 1 : n > most ? most : static_cast<int>(n);
  };
  g.ox = box.lo[0];
  g.oy = box.lo[1];
  g.oz = box.lo[2];
  g.nx = cells(0, fine.nx);
  g.ny = cells(1, fine.ny);
  g.nz = cells(2, fine.nz);
  return g;
}

// Device (or host) scratch, allocated by the backend for n particles and the neighbour grid.
struct RigidAggregatesBuffers {
  int* cell_aggregate = nullptr;   // [-] (fine grid cells) aggregate of each coarse cell, -1 none
  int* aggregate_of_id = nullptr;  // [-] (n) aggregate of each particle id, -1 none
  double* center = nullptr;        // [m] (3 kMaxAggregates) coarse cell centre of each aggregate
  double* matrix = nullptr;        // (kMaxCoarseDofs^2) Z^T A Z, then minus its inverse
  double* pivot = nullptr;         // (kMaxCoarseDofs) row k of the sweep's step k
  double* diagonal = nullptr;      // (kMaxCoarseDofs) diagonal of Z^T A Z, for the drop test
  double* y = nullptr;             // [m/s] (kMaxCoarseDofs) Z^T r
  double* e = nullptr;             // [m/s] (kMaxCoarseDofs) the coarse correction
  // Host executors: this solve's particles (slots) of each aggregate, in slot order, for a
  // restriction without shared sums.
  int* member = nullptr;        // [-] (n) slots, aggregate by aggregate
  int* member_start = nullptr;  // [-] (kMaxAggregates + 1) aggregate a's are [start[a], start[a+1])
};

// What a backend allocates for n particles over `fine_cells` neighbour-grid cells: one int block
// and one double block.
inline std::size_t rigid_aggregates_ints(std::size_t fine_cells, std::size_t n) {
  return fine_cells + 2 * n + kMaxAggregates + 1;
}
inline constexpr std::size_t kRigidAggregatesDoubles =
    3 * kMaxAggregates + std::size_t{kMaxCoarseDofs} * kMaxCoarseDofs + 4 * kMaxCoarseDofs;

// The buffers in those blocks.
inline RigidAggregatesBuffers rigid_aggregates_buffers(int* ints, std::size_t fine_cells,
                                                       std::size_t n, double* doubles) {
  constexpr std::size_t m = kMaxCoarseDofs;
  RigidAggregatesBuffers b;
  b.cell_aggregate = ints;
  b.aggregate_of_id = ints + fine_cells;
  b.member = b.aggregate_of_id + n;
  b.member_start = b.member + n;
  b.center = doubles;
  b.matrix = b.center + 3 * kMaxAggregates;
  b.pivot = b.matrix + m * m;
  b.diagonal = b.pivot + m;
  b.y = b.diagonal + m;
  b.e = b.y + m;
  return b;
}

// The coarse level as the solve keeps it between steps (host side).
struct RigidAggregates {
  RigidAggregatesBuffers buf;
  bool on = false;      // physics.viscosity.preconditioner: two_level (buffers allocated)
  CoarseGrid fine;      // the neighbour grid (buf.cell_aggregate has fine.cells() entries)
  CoarseGrid grid;      // of the last rebuild
  int aggregates = 0;   // of the last rebuild
  int age = 0;          // solves since the last rebuild
  bool rebuild = true;  // rebuild at the next solve
};

// What the per-particle passes read (captured by value).
struct CoarseView {
  CoarseGrid grid;
  const int* aggregate_of_id = nullptr;
  const double* center = nullptr;
  const double* e = nullptr;
  // 6-vector [v; d x v] of the rigid motions' coupling to v at offset d from the centre.
  GS_HD static void moments(const Vec3<double>& v, const Vec3<double>& d, double* a) {
    const Vec3<double> m = cross(d, v);
    a[0] = v.x, a[1] = v.y, a[2] = v.z, a[3] = m.x, a[4] = m.y, a[5] = m.z;
  }
  // (Z e)_i: t + w x (x_i - c) of particle i's aggregate (zero without one).
  template <typename Real>
  GS_HD Vec3<double> prolong(const ParticleView<Real>& p, int i) const {
    const int a = aggregate_of_id[p.id[i]];
    if (a < 0) return {};
    const double* t = e + 6 * a;
    const Vec3<double> d{p.x[i] - center[3 * a], p.y[i] - center[3 * a + 1],
                         p.z[i] - center[3 * a + 2]};
    return Vec3<double>{t[0], t[1], t[2]} + cross(Vec3<double>{t[3], t[4], t[5]}, d);
  }
};

// Adds v to *to: atomically on a GPU; on the host only inside serial_scatter's one loop.
GS_HD GS_INLINE void scatter_add(double* to, double v) {
#ifdef __CUDA_ARCH__
  atomicAdd(to, v);
#else
  *to += v;
#endif
}

// y[6 a + k] += u[k] for k < 6 where a >= 0 (each thread its own a; a < 0 adds nothing): on a GPU
// each run of a full warp's lanes with one aggregate first sums itself (a segmented scan) and its
// last lane adds the total, because thousands of particles share each aggregate and atomics on one
// address serialise (the fused restriction was two thirds of a 1e6-particle implicit step with an
// atomic per particle). Particles are in cell order, so a warp holds a few long runs. Elsewhere
// scatter_add's.
GS_HD GS_INLINE void scatter_add_moments(double* y, int a, const double* u) {
#ifdef __CUDA_ARCH__
  const unsigned warp = __activemask();
  if (warp == 0xffffffffu) {
    unsigned lane;
    asm("mov.u32 %0, %%laneid;" : "=r"(lane));
    const int before = __shfl_up_sync(warp, a, 1);
    const int after = __shfl_down_sync(warp, a, 1);
    const unsigned heads = __ballot_sync(warp, lane == 0 || before != a);
    const unsigned head = 31 - __clz(heads & (0xffffffffu >> (31 - lane)));  // my run's first lane
    double v[6];
    for (int k = 0; k < 6; ++k) v[k] = u[k];
    for (unsigned offset = 1; offset < 32; offset *= 2)
      for (int k = 0; k < 6; ++k) {
        const double o = __shfl_up_sync(warp, v[k], offset);
        if (lane >= head + offset) v[k] += o;
      }
    if (a >= 0 && (lane == 31 || after != a))
      for (int k = 0; k < 6; ++k) atomicAdd(&y[6 * a + k], v[k]);
    return;
  }
#endif
  if (a < 0) return;
  for (int k = 0; k < 6; ++k) scatter_add(&y[6 * a + k], u[k]);
}

// m[row + r][col + c] += w u_r v_c for r, c < 6 (m: the dense matrix of `dofs` columns).
GS_HD GS_INLINE void scatter_add_outer(double* m, int dofs, int row, int col, const double* u,
                                       const double* v, double w) {
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) scatter_add(&m[(row + r) * dofs + col + c], w * u[r] * v[c]);
}

// fn(i) for i in [0, n) where fn sums into shared entries (scatter_add): one thread per i with
// atomics on an executor with lane groups (a GPU), one serial loop in index order elsewhere.
template <Executor Exec, typename Fn>
void serial_scatter(Exec& exec, const char* label, int n, const Fn& fn) {
  if constexpr (kHasGroups<Exec>) {
    exec.parallel_for(label, n, fn);
  } else {
    exec.parallel_for(label, 1, [=](int) {
      for (int i = 0; i < n; ++i) fn(i);
    });
  }
}

// Entry rc = r m + c of step k of Goodnight's sweep of the m x m symmetric matrix mat, with row k
// before the step in pivot and pivot / mat_kk in scaled. After every k the matrix is minus its
// inverse. A pivot below 1e-12 of its diagonal (the rotations of an aggregate of one or two
// particles, or of particles on a line) is dropped: its row and column become zero, the inverse
// of the rest.
GS_HD GS_INLINE void sweep_entry(double* mat, const double* pivot, const double* scaled,
                                 const double* diagonal, int m, int k, int rc) {
  const int r = rc / m, c = rc % m;
  const double d = pivot[k];
  if (!(d > 1e-12 * diagonal[k])) {
    if (r == k || c == k) mat[rc] = 0;
    return;
  }
  if (r == k && c == k)
    mat[rc] = -1 / d;
  else if (r == k)
    mat[rc] = scaled[c];
  else if (c == k)
    mat[rc] = scaled[r];
  else
    mat[rc] -= pivot[r] * scaled[c];
}

// Goodnight's sweep on an executor with groups (a GPU): m steps of two passes each (the pivot row,
// then every entry), which run_fused runs as one kernel (2m barriers, not 2m launches).
struct CoarseSweep {
  double* mat;
  double* pivot;
  double* scaled;
  const double* diagonal;
  int m;
  GS_HD_TEMPLATE
  template <typename E>
  GS_HD void operator()(E& exec) const {
    double* const a = mat;
    double* const pv = pivot;
    double* const sc = scaled;
    const double* const dg = diagonal;
    const int n = m;
    for (int k = 0; k < n; ++k) {
      exec.parallel_for("viscosity coarse", n, [=] GS_HD(int c) {
        pv[c] = a[k * n + c];
        sc[c] = a[k * n + c] / a[k * n + k];
      });
      exec.parallel_for("viscosity coarse", n * n,
                        [=] GS_HD(int rc) { sweep_entry(a, pv, sc, dg, n, k, rc); });
    }
  }
};

// Marks the coarse cells of the free particles of `grid` in cell_aggregate (1, else 0) and
// returns how many are marked.
template <typename Real, Executor Exec>
int mark_coarse_cells(Exec& exec, const RigidAggregatesBuffers& b, const CoarseGrid& grid,
                      const ParticleView<Real>& p, const std::uint8_t* fixed) {
  int* const mark = b.cell_aggregate;
  exec.parallel_for("viscosity coarse", grid.cells(), [=] GS_HD(int c) { mark[c] = 0; });
  // Every writer stores the same 1: no order matters.
  serial_scatter(exec, "viscosity coarse", p.n, [=] GS_HD(int i) {
    if (!fixed[i]) mark[grid.cell_of(p.x[i], p.y[i], p.z[i])] = 1;
  });
  return exec.parallel_reduce(
      "viscosity coarse", grid.cells(), 0, [=] GS_HD(int c) { return mark[c]; },
      [] GS_HD(int u, int v) { return u + v; });
}

// Rebuilds the aggregates and minus the inverse of Z^T A Z for this step's system: A's rows as
// weiler_apply has them (pair coefficients `coeff(i, visit, j, r2)`, fixed rows the identity).
template <typename Real, Executor Exec, typename Pairs, typename Coeff>
void rebuild_rigid_aggregates(Exec& exec, RigidAggregates& agg, const Pairs& pairs,
                              const ParticleView<Real>& p, double dt, const Coeff& coeff,
                              const std::uint8_t* fixed) {
  const RigidAggregatesBuffers b = agg.buf;
  // The finest cells (factor 2 up) over the free particles that give at most kMaxAggregates
  // aggregates.
  const FreeBox box = exec.parallel_reduce(
      "viscosity coarse", p.n, FreeBox{},
      [=] GS_HD(int i) {
        FreeBox f;
        if (fixed[i]) return f;
        f.lo[0] = f.hi[0] = p.x[i];
        f.lo[1] = f.hi[1] = p.y[i];
        f.lo[2] = f.hi[2] = p.z[i];
        return f;
      },
      [] GS_HD(FreeBox u, const FreeBox& v) {
        for (int a = 0; a < 3; ++a) {
          u.lo[a] = u.lo[a] < v.lo[a] ? u.lo[a] : v.lo[a];
          u.hi[a] = u.hi[a] > v.hi[a] ? u.hi[a] : v.hi[a];
        }
        return u;
      });
  int factor = 2, count = 0;
  CoarseGrid grid;
  for (;; ++factor) {
    grid = coarse_grid(agg.fine, box, factor);
    count = mark_coarse_cells(exec, b, grid, p, fixed);
    if (count <= kMaxAggregates || grid.cells() == 1) break;
  }
  agg.grid = grid;
  agg.aggregates = count;
  agg.age = 0;
  agg.rebuild = false;
  // Aggregate numbers in cell order (one serial loop over the coarse cells: the same on any
  // executor), each with its cell's centre.
  const int cells = grid.cells();
  exec.parallel_for("viscosity coarse", 1, [=] GS_HD(int) {
    int next = 0;
    for (int c = 0; c < cells; ++c) {
      if (!b.cell_aggregate[c]) {
        b.cell_aggregate[c] = -1;
        continue;
      }
      const Vec3<double> o = grid.center(c);
      b.center[3 * next] = o.x, b.center[3 * next + 1] = o.y, b.center[3 * next + 2] = o.z;
      b.cell_aggregate[c] = next++;
    }
  });
  exec.parallel_for("viscosity coarse", p.n, [=] GS_HD(int i) {
    b.aggregate_of_id[p.id[i]] =
        fixed[i] ? -1 : b.cell_aggregate[grid.cell_of(p.x[i], p.y[i], p.z[i])];
  });
  // Z^T A Z: the identity's sum_i Z_i^T Z_i and, for every pair across aggregates, w (a_I - a_J)
  // (a_I - a_J)^T with w = -dt s_ij >= 0 and a = [x_ij; d x x_ij] of each side (a fixed neighbour:
  // the a_I a_I^T term only). Each ordered pair adds its own row's blocks (I,I) and (I,J).
  const int m = 6 * count;
  double* const mat = b.matrix;
  double* const jacobi = b.pivot;  // free until the sweep
  exec.parallel_for("viscosity coarse", m * m, [=] GS_HD(int k) { mat[k] = 0; });
  exec.parallel_for("viscosity coarse", m, [=] GS_HD(int k) { jacobi[k] = 0; });
  const int* const agg_of = b.aggregate_of_id;
  const double* const center = b.center;
  serial_scatter(exec, "viscosity coarse", p.n, [=] GS_HD(int i) {
    const int I = agg_of[p.id[i]];
    if (I < 0) return;
    const Vec3<double> di{p.x[i] - center[3 * I], p.y[i] - center[3 * I + 1],
                          p.z[i] - center[3 * I + 2]};
    double a[6], bj[6];
    for (int k = 0; k < 3; ++k) {
      const Vec3<double> unit{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
      CoarseView::moments(unit, di, a);
      scatter_add_outer(mat, m, 6 * I, 6 * I, a, a, 1);
      for (int c = 0; c < 6; ++c) scatter_add(&jacobi[6 * I + c], a[c] * a[c]);
    }
    int visit = 0;
    pairs(i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
      const int v = visit++;
      if (j == i) return;
      const int J = fixed[j] ? -1 : agg_of[p.id[j]];
      const double w = -dt * coeff(i, v, j, r2);
      const Vec3<double> x{double(dx), double(dy), double(dz)};
      CoarseView::moments(x, di, a);
      for (int c = 0; c < 6; ++c) scatter_add(&jacobi[6 * I + c], w * a[c] * a[c]);
      if (J == I) return;  // a rigid motion of one aggregate does not stretch its own pairs
      scatter_add_outer(mat, m, 6 * I, 6 * I, a, a, w);
      if (J < 0) return;
      const Vec3<double> dj{p.x[j] - center[3 * J], p.y[j] - center[3 * J + 1],
                            p.z[j] - center[3 * J + 2]};
      CoarseView::moments(x, dj, bj);
      scatter_add_outer(mat, m, 6 * I, 6 * J, a, bj, -w);
    });
  });
  // Goodnight's sweep over every row turns the matrix into minus its inverse: m steps, as one
  // kernel on a GPU (CoarseSweep) and as one serial loop on other executors (m barriers of a
  // parallel loop cost more than the arithmetic on a busy CPU), whose rows other than k are the
  // same arithmetic as sweep_entry's in a loop the compiler vectorises.
  double* const pivot = b.pivot;  // the kept flags' buffer, no longer read
  double* const scaled = b.y;     // free until the solve
  double* const diagonal = b.diagonal;
  // Keep the unknowns block Jacobi underdamps (kCoarseKeep); a dropped one's row and column are
  // zero, which the sweep's pivot test drops.
  exec.parallel_for("viscosity coarse", m, [=] GS_HD(int k) {
    jacobi[k] = mat[k * m + k] < kCoarseKeep * jacobi[k] ? 1 : 0;
  });
  exec.parallel_for("viscosity coarse", m * m, [=] GS_HD(int rc) {
    if (jacobi[rc / m] == 0 || jacobi[rc % m] == 0) mat[rc] = 0;
  });
  exec.parallel_for("viscosity coarse", m, [=] GS_HD(int k) {
    diagonal[k] = mat[k * m + k];
    mat[k * m + k] *= 1 + kCoarseRegularization;
  });
  if constexpr (kHasGroups<Exec>) {
    run_fused(exec, "viscosity coarse sweep", m, CoarseSweep{mat, pivot, scaled, diagonal, m});
  } else {
    exec.parallel_for("viscosity coarse", 1, [=](int) {
      for (int k = 0; k < m; ++k) {
        const double d = mat[k * m + k];
        if (!(d > 1e-12 * diagonal[k])) {  // dropped: sweep_entry zeroes row and column k only
          for (int c = 0; c < m; ++c) mat[k * m + c] = mat[c * m + k] = 0;
          continue;
        }
        for (int c = 0; c < m; ++c) {
          pivot[c] = mat[k * m + c];
          scaled[c] = mat[k * m + c] / d;
        }
        for (int r = 0; r < m; ++r) {
          double* const row = mat + static_cast<long long>(r) * m;
          if (r == k) {
            for (int c = 0; c < m; ++c) sweep_entry(mat, pivot, scaled, diagonal, m, k, r * m + c);
            continue;
          }
          const double pr = pivot[r];
          for (int c = 0; c < m; ++c) row[c] -= pr * scaled[c];
          sweep_entry(mat, pivot, scaled, diagonal, m, k, r * m + k);  // column k, undoing c = k
        }
      }
    });
  }
  // The fused restriction adds into y (CoarseFusedRestriction): zero after its use as scratch.
  if constexpr (kHasGroups<Exec>)
    exec.parallel_for("viscosity coarse", m, [=] GS_HD(int k) { scaled[k] = 0; });
}

// Groups this solve's free particles by aggregate into b.member (host executors: the restriction
// then sums each aggregate's particles in slot order, as the serial loop would, without shared
// sums). Particles are reordered every step and `fixed` changes with it, so once per solve.
template <typename Real, Executor Exec>
void group_rigid_aggregates(Exec& exec, const RigidAggregates& agg, const ParticleView<Real>& p,
                            const std::uint8_t* fixed) {
  const RigidAggregatesBuffers b = agg.buf;
  const int count = agg.aggregates;
  exec.parallel_for("viscosity coarse solve", 1, [=](int) {
    int* const start = b.member_start;
    for (int a = 0; a <= count; ++a) start[a] = 0;
    const auto aggregate = [=](int i) { return fixed[i] ? -1 : b.aggregate_of_id[p.id[i]]; };
    for (int i = 0; i < p.n; ++i)
      if (const int a = aggregate(i); a >= 0) ++start[a + 1];
    for (int a = 0; a < count; ++a) start[a + 1] += start[a];
    // start[a] as aggregate a's cursor: then it holds a's end, a + 1's start.
    for (int i = 0; i < p.n; ++i)
      if (const int a = aggregate(i); a >= 0) b.member[start[a]++] = i;
    for (int a = count; a > 0; --a) start[a] = start[a - 1];
    start[0] = 0;
  });
}

// sum_c row[c] y[c] with eight partial sums (a vector register's worth of independent chains; a
// fixed grouping, so the same bits for any thread count).
GS_HD GS_INLINE double coarse_row_dot(const double* row, const double* y, int m) {
  double s[8] = {};
  int c = 0;
  for (; c + 8 <= m; c += 8)
    for (int k = 0; k < 8; ++k) s[k] += row[c + k] * y[c + k];
  double tail = 0;
  for (; c < m; ++c) tail += row[c] * y[c];
  return ((s[0] + s[4]) + (s[1] + s[5])) + ((s[2] + s[6]) + (s[3] + s[7])) + tail;
}

// A GPU's restriction, fused into CG's passes so that an iteration spends no pass of its own on
// it: add_residual(i, r_i) adds particle i's share of Z^T r to y (atomics) inside the pass that
// updates the residual, and clear(i) zeroes y again inside the z pass, which reads only the
// solve's e. A rebuild leaves y zero. On host executors y is null and both do nothing: their
// restriction sums each aggregate's own particles in solve_rigid_aggregates (no shared sums).
template <typename Real>
struct CoarseFusedRestriction {
  ParticleView<Real> p;
  const std::uint8_t* fixed = nullptr;
  const int* aggregate_of_id = nullptr;
  const double* center = nullptr;
  double* y = nullptr;  // null: nothing to do
  int m = 0;            // [-] coarse unknowns
  GS_HD void add_residual(int i, const Vec3<double>& ri) const {
    if (y == nullptr) return;
    // Every lane reaches scatter_add_moments (a = -1: nothing to add), which sums a warp's lanes.
    const int a = fixed[i] ? -1 : aggregate_of_id[p.id[i]];
    double u[6] = {};
    if (a >= 0) {
      const Vec3<double> d{p.x[i] - center[3 * a], p.y[i] - center[3 * a + 1],
                           p.z[i] - center[3 * a + 2]};
      CoarseView::moments(ri, d, u);
    }
    scatter_add_moments(y, a, u);
  }
  GS_HD void clear(int i) const {
    if (y == nullptr) return;
    for (int k = i; k < m; k += p.n) y[k] = 0;
  }
};

// The fused restriction of this coarse level on executor Exec (a no-op one on host executors).
template <typename Real, PassExecutor Exec>
GS_HD CoarseFusedRestriction<Real> fused_restriction(const RigidAggregates& agg,
                                                     const ParticleView<Real>& p,
                                                     const std::uint8_t* fixed) {
  CoarseFusedRestriction<Real> f;
  f.p = p;
  if constexpr (kHasGroups<Exec>) {
    f.fixed = fixed;
    f.aggregate_of_id = agg.buf.aggregate_of_id;
    f.center = agg.buf.center;
    f.y = agg.buf.y;
    f.m = 6 * agg.aggregates;
  }
  return f;
}

// e = (Z^T A Z)^-1 Z^T r for the residual r, into agg.buf.e (nothing once gate->done); returns
// what the z pass reads. On a host executor, after this solve's group_rigid_aggregates, the
// restriction sums each aggregate's particles here; on a GPU y already holds Z^T r (the fused
// restriction) and the dense product takes a lane group per row.
GS_HD_TEMPLATE
template <typename Real, PassExecutor Exec>
GS_HD CoarseView solve_rigid_aggregates(Exec& exec, const RigidAggregates& agg,
                                        const ParticleView<Real>& p, Vec3Field<double> r,
                                        const LoopFlag* gate = nullptr) {
  const RigidAggregatesBuffers b = agg.buf;
  const int m = 6 * agg.aggregates;
  double* const y = b.y;
  const int* const agg_of = b.aggregate_of_id;
  const double* const center = b.center;
  const double* const mat = b.matrix;
  double* const e = b.e;
  if constexpr (kHasGroups<Exec>) {
    exec.parallel_for_groups("viscosity coarse solve", m, [=] GS_HD(int row, GroupOf<Exec> g) {
      if (gate && gate->done) return;  // the same for every lane of the group
      const double* const line = mat + static_cast<std::size_t>(row) * m;
      // Eight columns' loads at a time: each round of dependent loads is a trip to memory.
      constexpr int kBatch = 8;
      double sum = 0;
      for (int c0 = g.rank; c0 < m; c0 += kBatch * g.size) {
        double l[kBatch], v[kBatch];
        for (int k = 0; k < kBatch; ++k) {
          const int c = c0 + k * g.size;
          l[k] = c < m ? line[c] : 0;
          v[k] = c < m ? y[c] : 0;
        }
        for (int k = 0; k < kBatch; ++k) sum += l[k] * v[k];
      }
      sum = g.sum(sum);
      if (g.rank == 0) e[row] = -sum;
    });
  } else {
    const int* const member = b.member;
    const int* const start = b.member_start;
    exec.parallel_for("viscosity coarse solve", agg.aggregates, [=](int a) {
      if (gate && gate->done) return;
      double s[6] = {};
      for (int k = start[a]; k < start[a + 1]; ++k) {
        const int i = member[k];
        const Vec3<double> d{p.x[i] - center[3 * a], p.y[i] - center[3 * a + 1],
                             p.z[i] - center[3 * a + 2]};
        double u[6];
        CoarseView::moments(r.get(i), d, u);
        for (int c = 0; c < 6; ++c) s[c] += u[c];
      }
      for (int c = 0; c < 6; ++c) y[6 * a + c] = s[c];
    });
    exec.parallel_for("viscosity coarse solve", m, [=](int row) {
      if (gate && gate->done) return;
      e[row] = -coarse_row_dot(mat + static_cast<std::size_t>(row) * m, y, m);
    });
  }
  return {agg.grid, agg_of, center, e};
}

}  // namespace gs

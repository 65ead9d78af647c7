// Implicit viscosity of Weiler, Koschier, Brand and Bender 2018, "A Physically Consistent Implicit
// Viscosity Solver for SPH Fluids", Computer Graphics Forum 37(2), doi:10.1111/cgf.13349.
//
// The viscous velocity update is backward Euler, (I - dt/rho_i mu lap) v(t+dt) = v*, with their
// strain-rate based Laplacian (eq. 11 of the paper, d = 3):
//   (L v)_i = 2 (d + 2) sum_j mu_ij m / (rho_i rho_j) (v_ij . x_ij) / (|x_ij|^2 + 0.01 h^2)
//   gradW_ij
// where v_ij = v_i - v_j, x_ij = x_i - x_j and gradW_ij = g(r) x_ij (spiky gradient, g < 0). Each
// pair acts along x_ij with a factor symmetric in i and j, so pair forces are equal and opposite
// and central: linear and angular momentum are conserved and rigid motions cost nothing. mu_ij is
// the mean (mu_i + mu_j) / 2 of the per-particle viscosities, as in the explicit term; it is
// symmetric, which is all that conservation needs. With equal particle masses the system matrix A =
// I - dt L is symmetric and positive definite (I plus a graph Laplacian of 3x3 blocks -dt s_ij x_ij
// x_ij^T >= 0), so conjugate gradients apply (core/conjugate_gradient.h).
//
// Particles whose velocity the step prescribes (held, frozen, pressed on a no-slip wall: 0;
// gripped: their tweezers' velocity; core/wall_contact_coulomb.h) are not unknowns: their rows
// are the identity and their coupling to free neighbours moves to the right-hand side, which keeps
// A symmetric. After the solve the viscous acceleration is
// a_i = (L v)_i of the solution: v* + dt a then conserves momentum to round-off whatever the
// solver's tolerance (it differs from the solution by the final residual).
//
// The solve runs in double for every working precision: at 1e10 Pa s the entries of dt L reach
// 1e8 and more, and float round-off in A v would hide any residual below about 10.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>
#if defined(__AVX2__) && defined(__FMA__) && !defined(__CUDACC__)
#include <immintrin.h>
#endif

#include "core/conjugate_gradient.h"
#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/particle_state.h"
#include "core/rigid_aggregates_vanek1996.h"
#include "core/step_params.h"
#include "core/vec3.h"
#include "core/wall_contact_coulomb.h"

namespace gs {

// A symmetric 3x3 matrix: xx, yy, zz, xy, xz, yz.
struct Sym3 {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

GS_HD GS_INLINE Vec3<double> operator*(const Sym3& m, const Vec3<double>& v) {
  return {m.xx * v.x + m.xy * v.y + m.xz * v.z, m.xy * v.x + m.yy * v.y + m.yz * v.z,
          m.xz * v.x + m.yz * v.y + m.zz * v.z};
}

// The inverse of a symmetric positive definite m, by cofactors.
GS_HD GS_INLINE Sym3 inverse(const Sym3& m) {
  Sym3 c;
  c.xx = m.yy * m.zz - m.yz * m.yz;
  c.yy = m.xx * m.zz - m.xz * m.xz;
  c.zz = m.xx * m.yy - m.xy * m.xy;
  c.xy = m.xz * m.yz - m.xy * m.zz;
  c.xz = m.xy * m.yz - m.xz * m.yy;
  c.yz = m.xy * m.xz - m.xx * m.yz;
  const double inv_det = 1.0 / (m.xx * c.xx + m.xy * c.xy + m.xz * c.xz);
  return {c.xx * inv_det, c.yy * inv_det, c.zz * inv_det,
          c.xy * inv_det, c.xz * inv_det, c.yz * inv_det};
}

// The pairs of particle i as the solver visits them: the step's neighbour lists. A test may pass
// another visitor with the same call (a periodic box).
template <typename Real>
struct ListPairs {
  NeighborView<Real> nb;
  ParticleView<Real> p;
  template <typename Fn>
  GS_HD GS_INLINE void operator()(int i, Fn&& fn) const {
    for_each_neighbor(nb, p, i, fn);
  }
  // Lane g.rank's share of the same pairs, fn(visit, j, dx, dy, dz, r2): list entries rank, rank +
  // size, ..., each with its place in operator()'s order; past the list's capacity a share of the
  // grid's candidates, visit kUnknownVisit (its coefficient is computed, not read).
  static constexpr int kUnknownVisit = 1 << 30;
  template <LaneGroup G, typename Fn>
  GS_HD GS_INLINE void group(int i, const G& g, Fn&& fn) const {
    const int count = nb.count[i];
    if (count >= nb.capacity) {
      for_each_neighbor_group(nb, p, i, g, [&](int j, Real dx, Real dy, Real dz, Real r2) {
        fn(kUnknownVisit, j, dx, dy, dz, r2);
      });
      return;
    }
    const int* const row = nb.list + static_cast<long long>(i) * nb.row_stride;
    const Real xi = p.x[i], yi = p.y[i], zi = p.z[i];
    for (int k = g.rank; k < count; k += g.size) {
      const int j = row[static_cast<long long>(k) * nb.col_stride];
      const Real dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
      fn(k, j, dx, dy, dz, dx * dx + dy * dy + dz * dz);
    }
  }
};

// The factor 2 (d + 2) = 10 of eq. 11 holds where the neighbour sums approach integrals; with h =
// 2 spacings a lattice particle has 26 neighbours and the sum gives about 0.64 of the continuum's
// shear Laplacian. This returns the factor that makes it exact for a shear flow u_x(y) on the rest
// lattice of `spacing` with SPH density sp.rho0 and mass density m / spacing^3 (second-order Taylor
// expansion of v_ij: (L u)_x = -kappa/2 m / rho0^2 sum_j g_j x_j^2 y_j^2 / (r_j^2 + 0.01 h^2) u_x''
// must equal u_x'' spacing^3 / m).
template <typename Real>
double weiler_lattice_scale(const StepParams<Real>& sp, double spacing) {
  const KernelCoeffs<Real>& k = sp.kernel;
  const int reach = static_cast<int>(std::ceil(double(k.h) / spacing));
  double sum = 0;  // [m^2] sum_j g_j x_j^2 y_j^2 / (r_j^2 + 0.01 h^2), g in [1/m^5]
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double x = a * spacing, y = b * spacing, z = c * spacing, r2 = x * x + y * y + z * z;
        if (r2 == 0 || r2 >= double(k.h2)) continue;
        const double g = spiky_grad_factor(k, static_cast<Real>(std::sqrt(r2)));
        sum += g * x * x * y * y / (r2 + 0.01 * double(k.h2));
      }
  const double m = sp.mass, rho0 = sp.rho0, volume = spacing * spacing * spacing;
  return -2.0 * rho0 * rho0 * volume / (m * m * sum);
}

// Whether the step prescribes particle i's velocity, and that velocity.
GS_HD GS_INLINE bool weiler_prescribed(std::uint32_t f) {
  return (f & (flag::kFixed | flag::kFrozen | flag::kGripped)) != 0;
}
template <typename Real>
GS_HD GS_INLINE Vec3<double> weiler_prescribed_velocity(const StepParams<Real>& sp,
                                                        std::uint32_t f) {
  if (!(f & flag::kGripped)) return {};
  const TweezersParams<Real>& t = sp.tool[tool_of(f)];
  return {double(t.vx), double(t.vy), double(t.vz)};
}

// s_ij of (L v)_i = sum_j s_ij (v_ij . x_ij) x_ij (eq. 11 with gradW_ij = g x_ij), symmetric in
// i and j; zero for j = i.
template <typename Real>
GS_HD GS_INLINE double weiler_pair(const StepParams<Real>& sp, Real mui, Real muj, Real rhoi,
                                   Real rhoj, Real r2) {
  const double r = std::sqrt(double(r2)), h2 = double(sp.kernel.h2);
  const double mu = 0.5 * (double(mui) + double(muj));
  const double g = spiky_grad_factor(sp.kernel, static_cast<Real>(r));
  return double(sp.weiler_scale) * mu * double(sp.mass) / (double(rhoi) * double(rhoj)) * g /
         (double(r2) + 0.01 * h2);
}

// Where the solve keeps s_ij: visit k of particle i's pairs (in the visitor's order, i itself
// included) at s[i * row_stride + k * col_stride] for k < capacity, written once per step by
// weiler_setup_row and read by every CG iteration; later visits (a neighbour list past its
// capacity) and capacity 0 recompute s_ij, which gives the same bits (one function, in double).
struct WeilerPairCoeffs {
  double* s = nullptr;  // [1/(s m^2)] (capacity entries per particle)
  int capacity = 0;
  long long row_stride = 0, col_stride = 1;
  GS_HD GS_INLINE double* at(int i, int k) const { return s + i * row_stride + k * col_stride; }
};

// s_ij of visit k of particle i: stored, or computed.
template <typename Real>
GS_HD GS_INLINE double weiler_coeff(const WeilerPairCoeffs& c, const ParticleView<Real>& p,
                                    const StepParams<Real>& sp, int i, int k, int j, Real r2) {
  if (k < c.capacity) return *c.at(i, k);
  return weiler_pair(sp, p.viscosity[i], p.viscosity[j], p.density[i], p.density[j], r2);
}

// A's rows as a host product reads them fastest (allocated by the CPU backend; none: the
// product walks the neighbour list, as on a GPU). With y_ij = sqrt(-dt s_ij) x_ij (s_ij <= 0),
//   (A u)_i = B_i u_i - sum_{j free} (u_j . y_ij) y_ij,  B_i = I + sum_j y_ij y_ij^T,
// the same operator as weiler_apply (to rounding; B_i is the diagonal block): per pair y_ij and j
// read in order and u_j (four pairs per AVX2 step where the host has it), where the list product
// gathers x_j and fixed[j] as well and recomputes x_ij. Written by weiler_setup_row each step.
struct WeilerRows {
  // (n capacity each) row i's records from i capacity: y_ij's components and j
  double* y[3] = {nullptr, nullptr, nullptr};  // [-]
  int* j = nullptr;                            // [-] free neighbour
  Sym3* block = nullptr;                       // (n) B_i
  int* count = nullptr;  // (n) records of row i; -1: past capacity (the list product)
  int capacity = 0;
  GS_HD bool on() const { return j != nullptr; }
};

// Host memory of WeilerRows for n particles of `capacity` records (the CPU backend, tests).
struct WeilerRowsStorage {
  std::vector<double> y;
  std::vector<int> ints;  // j, then the counts
  std::vector<Sym3> block;
  WeilerRows allocate(std::size_t n, int capacity) {
    const std::size_t records = n * static_cast<std::size_t>(capacity);
    y.assign(3 * records, 0.0);
    ints.assign(records + n, 0);
    block.assign(n, Sym3{});
    return {{y.data(), y.data() + records, y.data() + 2 * records},
            ints.data(),
            block.data(),
            ints.data() + records,
            capacity};
  }
};

// (L v)_i over all neighbours, v given for every particle (the prescribed ones included).
template <typename Real, typename Pairs>
GS_HD GS_INLINE Vec3<double> weiler_laplacian(const Pairs& pairs, const ParticleView<Real>& p,
                                              const StepParams<Real>& sp, const WeilerPairCoeffs& c,
                                              Vec3Field<double> v, int i) {
  const Vec3<double> vi = v.get(i);
  Vec3<double> a;
  int k = 0;
  pairs(i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    const int visit = k++;
    if (j == i) return;
    const Vec3<double> xij{double(dx), double(dy), double(dz)};
    a += (weiler_coeff(c, p, sp, i, visit, j, r2) * dot(vi - v.get(j), xij)) * xij;
  });
  return a;
}

// Pair (i, j), visit `visit` of i, of (L u)_i over the unknowns: s_ij ((u_i - u_j) . x_ij) x_ij
// with u_j = 0 for a prescribed j (fixed[j] != 0: its value sits in b).
template <typename Real>
GS_HD GS_INLINE Vec3<double> weiler_row_term(const ParticleView<Real>& p,
                                             const StepParams<Real>& sp, const WeilerPairCoeffs& c,
                                             const std::uint8_t* fixed, Vec3Field<double> u,
                                             const Vec3<double>& ui, int i, int visit, int j,
                                             Real dx, Real dy, Real dz, Real r2) {
  const Vec3<double> xij{double(dx), double(dy), double(dz)};
  const Vec3<double> uj = fixed[j] ? Vec3<double>{} : u.get(j);
  return (weiler_coeff(c, p, sp, i, visit, j, r2) * dot(ui - uj, xij)) * xij;
}

// Row i of A u over the unknowns: prescribed entries of u (fixed[j] != 0) do not couple (their
// values sit in b).
template <typename Real, typename Pairs>
GS_HD GS_INLINE Vec3<double> weiler_apply(const Pairs& pairs, const ParticleView<Real>& p,
                                          const StepParams<Real>& sp, const WeilerPairCoeffs& c,
                                          const std::uint8_t* fixed, Vec3Field<double> u, int i) {
  const Vec3<double> ui = u.get(i);
  if (fixed[i]) return ui;
  Vec3<double> lap;
  int k = 0;
  pairs(i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    const int visit = k++;
    if (j != i) lap += weiler_row_term(p, sp, c, fixed, u, ui, i, visit, j, dx, dy, dz, r2);
  });
  return ui - double(sp.dt) * lap;
}

// weiler_apply over a lane group (every lane gets the row): each lane sums its share of the pairs,
// then the group adds the shares. A small body on a GPU has too few particles to fill it with one
// thread per row, and a row's ~30 pairs in one thread made the product latency-bound.
template <typename Real, LaneGroup G>
GS_HD GS_INLINE Vec3<double> weiler_apply_group(
    const ListPairs<Real>& pairs, const ParticleView<Real>& p, const StepParams<Real>& sp,
    const WeilerPairCoeffs& c, const std::uint8_t* fixed, Vec3Field<double> u, int i, const G& g) {
  const Vec3<double> ui = u.get(i);
  if (fixed[i]) return ui;
  double lap[3] = {0, 0, 0};
  pairs.group(i, g, [&](int visit, int j, Real dx, Real dy, Real dz, Real r2) {
    if (j == i) return;
    const Vec3<double> t = weiler_row_term(p, sp, c, fixed, u, ui, i, visit, j, dx, dy, dz, r2);
    lap[0] += t.x;
    lap[1] += t.y;
    lap[2] += t.z;
  });
  g.sum_each(lap, 3);
  return ui - double(sp.dt) * Vec3<double>{lap[0], lap[1], lap[2]};
}

// Row i of A u from the rows' records (rows.on()), or the list where the row did not fit.
template <typename Real, typename Pairs>
GS_HD GS_INLINE Vec3<double> weiler_apply_rows(const WeilerRows& rows, const Pairs& pairs,
                                               const ParticleView<Real>& p,
                                               const StepParams<Real>& sp,
                                               const WeilerPairCoeffs& c, const std::uint8_t* fixed,
                                               Vec3Field<double> u, int i) {
  const Vec3<double> ui = u.get(i);
  if (fixed[i]) return ui;
  const int count = rows.count[i];
  if (count < 0) return weiler_apply(pairs, p, sp, c, fixed, u, i);
  Vec3<double> a = rows.block[i] * ui;
  const long long base = static_cast<long long>(i) * rows.capacity;
  const double *const y0 = rows.y[0] + base, *const y1 = rows.y[1] + base,
                      *const y2 = rows.y[2] + base;
  const int* const nj = rows.j + base;
  int k = 0;
#if defined(__AVX2__) && defined(__FMA__) && !defined(__CUDACC__)
  // Four records at a time (a fixed grouping: the same bits for any thread count).
  __m256d s0 = _mm256_setzero_pd(), s1 = s0, s2 = s0;
  // The masked form with a zero source: GCC 12 warns of the plain one's undefined source.
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  const auto gather = [&](const double* v, __m128i jj) {
    return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), v, jj, all, 8);
  };
  for (; k + 4 <= count; k += 4) {
    const __m128i jj = _mm_loadu_si128(reinterpret_cast<const __m128i*>(nj + k));
    const __m256d a0 = _mm256_loadu_pd(y0 + k), a1 = _mm256_loadu_pd(y1 + k),
                  a2 = _mm256_loadu_pd(y2 + k);
    const __m256d t =
        _mm256_fmadd_pd(gather(u.x, jj), a0,
                        _mm256_fmadd_pd(gather(u.y, jj), a1, _mm256_mul_pd(gather(u.z, jj), a2)));
    s0 = _mm256_fmadd_pd(t, a0, s0);
    s1 = _mm256_fmadd_pd(t, a1, s1);
    s2 = _mm256_fmadd_pd(t, a2, s2);
  }
  const auto total = [](__m256d v) {
    const __m128d h = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    return _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
  };
  a -= Vec3<double>{total(s0), total(s1), total(s2)};
#endif
  for (; k < count; ++k) {
    const Vec3<double> y{y0[k], y1[k], y2[k]};
    a -= dot(u.get(nj[k]), y) * y;
  }
  return a;
}

// What one step's setup gives a row: the inverse of A's 3x3 diagonal block (the block-Jacobi
// preconditioner; I for a prescribed particle) and the prescribed neighbours' coupling
// dt sum_j s_ij (v_j . x_ij) x_ij (b_i = v*_i less it).
struct WeilerRow {
  Sym3 block_inverse;
  Vec3<double> known;
};

// Stores s_ij for the visits of particle i that fit c and returns its WeilerRow, v holding the
// prescribed velocities. The diagonal block is I - dt sum_j s_ij x_ij x_ij^T. A prescribed row
// reads no coefficient: it stores none.
template <typename Real, typename Pairs>
GS_HD GS_INLINE WeilerRow weiler_setup_row(const Pairs& pairs, const ParticleView<Real>& p,
                                           const StepParams<Real>& sp, const WeilerPairCoeffs& c,
                                           const WeilerRows& rows, const std::uint8_t* fixed,
                                           Vec3Field<double> v, int i) {
  Sym3 d{1, 1, 1, 0, 0, 0};
  Vec3<double> known;
  if (fixed[i]) return {d, known};
  const Real mui = p.viscosity[i], rhoi = p.density[i];
  const double dt = sp.dt;
  int k = 0, stored = 0;
  const bool records = rows.on();
  const long long base = static_cast<long long>(i) * rows.capacity;
  pairs(i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    const int visit = k++;
    if (j == i) return;
    const double s = weiler_pair(sp, mui, p.viscosity[j], rhoi, p.density[j], r2);
    if (visit < c.capacity) *c.at(i, visit) = s;
    const double x = dx, y = dy, z = dz, cd = -dt * s;
    if (records && !fixed[j] && cd > 0) {
      if (stored < rows.capacity) {
        const double w = std::sqrt(cd);
        rows.y[0][base + stored] = w * x;
        rows.y[1][base + stored] = w * y;
        rows.y[2][base + stored] = w * z;
        rows.j[base + stored] = j;
      }
      ++stored;
    }
    d.xx += cd * x * x;
    d.yy += cd * y * y;
    d.zz += cd * z * z;
    d.xy += cd * x * y;
    d.xz += cd * x * z;
    d.yz += cd * y * z;
    if (fixed[j]) {
      const Vec3<double> xij{x, y, z};
      known += (s * dot(v.get(j), xij)) * xij;
    }
  });
  if (records) {
    rows.block[i] = d;
    rows.count[i] = stored <= rows.capacity ? stored : -1;
  }
  return {inverse(d), dt * known};
}

// The solve's scalars in the executor's memory: CG's, then d . A d of the initial guess's line
// and the step c along it.
struct WeilerScalars {
  CgScalars cg;
  double gag = 0;
  double c = 0;
};

// The solver's scratch, allocated once by the backend: the CG vectors, the inverse diagonal
// blocks and prescribed marks (n entries each), the pair coefficients and the coarse level.
struct WeilerBuffers {
  CgVectors cg;
  Sym3* block = nullptr;          // [-] (n) inverse 3x3 diagonal blocks of A
  std::uint8_t* fixed = nullptr;  // [-] (n) 1 where the step prescribes the velocity
  WeilerPairCoeffs pairs;
  WeilerRows rows;  // the host product's records (core/cpu); none: the list product
  WeilerScalars* scalars = nullptr;  // in the executor's memory (the device's on a GPU)
  // The two-level preconditioner's coarse level (core/rigid_aggregates_vanek1996.h), kept by the
  // backend between steps; null or off: block Jacobi alone.
  RigidAggregates* coarse = nullptr;
};

// s_ij of visit k of particle i as the coarse assembly asks for it (a named functor: nvcc wants
// no lambda inside the lambda that captures it).
template <typename Real>
struct WeilerCoeffAt {
  WeilerPairCoeffs c;
  ParticleView<Real> p;
  StepParams<Real> sp;
  GS_HD double operator()(int i, int k, int j, Real r2) const {
    return weiler_coeff(c, p, sp, i, k, j, r2);
  }
};

// The coarse level's step between CG's residual and preconditioner passes.
template <typename Real, typename Exec>
struct WeilerCoarseStep {
  Exec& exec;
  RigidAggregates coarse;  // coarse.on false: none
  ParticleView<Real> p;
  const std::uint8_t* fixed;
  GS_HD bool active() const { return coarse.on; }
  GS_HD_TEMPLATE
  GS_HD void operator()(Vec3Field<double> r, const LoopFlag* gate) const {
    if (coarse.on) solve_rigid_aggregates(exec, coarse, p, r, gate);
  }
  GS_HD CoarseFusedRestriction<Real> fused() const {
    if (!coarse.on) return {};
    return fused_restriction<Real, Exec>(coarse, p, fixed);
  }
};

// What a product with A reads: the pairs and particles, the step's parameters, the stored pair
// coefficients, the host's row records and the prescribed marks.
template <typename Real, typename Pairs>
struct WeilerSystem {
  Pairs pairs;
  ParticleView<Real> p;
  StepParams<Real> sp;
  WeilerPairCoeffs coeffs;
  WeilerRows rows;
  const std::uint8_t* fixed;
};

// out = A in on the executor, then finish(in . out) there; nothing once gate->done (gate null:
// always). A named functor: nvcc allows device lambdas in member functions.
template <typename Real, typename Exec, typename Pairs>
struct WeilerApply {
  Exec& exec;
  WeilerSystem<Real, Pairs> a;
  GS_HD_TEMPLATE
  template <typename Finish>
  GS_HD void operator()(Vec3Field<double> in, Vec3Field<double> out, const Finish& finish,
                        const LoopFlag* gate) const {
    const Pairs pr = a.pairs;
    const ParticleView<Real> pv = a.p;
    const StepParams<Real> s = a.sp;
    const WeilerPairCoeffs c = a.coeffs;
    const WeilerRows ro = a.rows;
    const std::uint8_t* const f = a.fixed;
    // Where the executor spreads a particle over several lanes (a small body on a GPU): the product
    // by lane groups, its dot in the same pass (exec.reduce_into_groups, which such an executor
    // offers with lanes_for).
    if constexpr (kHasGroups<Exec> && std::is_same_v<Pairs, ListPairs<Real>> &&
                  requires { exec.lanes_for(0); }) {
      if (exec.lanes_for(pv.n) > 1) {
        exec.reduce_into_groups(
            "viscosity cg", pv.n, 0.0,
            [=] GS_HD(int i, GroupOf<Exec> g) {
              if (gate && gate->done) return 0.0;
              const Vec3<double> ai = weiler_apply_group(pr, pv, s, c, f, in, i, g);
              if (g.rank == 0) out.set(i, ai);
              return dot(in.get(i), ai);
            },
            [] GS_HD(double u, double w) { return u + w; }, finish);
        return;
      }
    }
    reduce_into(
        exec, "viscosity cg", pv.n, 0.0,
        [=] GS_HD(int i) {
          if (gate && gate->done) return 0.0;
          const Vec3<double> ai = ro.on() ? weiler_apply_rows(ro, pr, pv, s, c, f, in, i)
                                          : weiler_apply(pr, pv, s, c, f, in, i);
          out.set(i, ai);
          return dot(in.get(i), ai);
        },
        [] GS_HD(double u, double w) { return u + w; }, finish);
  }
};

// The CG solve of the implicit step on executor E: the step's own, or the one run_fused picks (on a
// GPU, for a small body, the device executor that runs the whole loop as one kernel).
template <typename Real, typename Pairs, typename Precondition>
struct WeilerCg {
  WeilerSystem<Real, Pairs> a;
  RigidAggregates coarse;  // coarse.on false: block Jacobi alone
  CgVectors v;
  CgScalars* s;
  Precondition precondition;
  CgSettings settings;
  GS_HD_TEMPLATE
  template <typename E>
  GS_HD void operator()(E& e) const {
    const WeilerApply<Real, E, Pairs> apply{e, a};
    conjugate_gradient(e, a.p.n, v, s, apply, precondition, settings, true,
                       WeilerCoarseStep<Real, E>{e, coarse, a.p, a.fixed});
  }
};

struct WeilerLineProduct {
  WeilerScalars* s;
  GS_HD void operator()(double gag) const { s->gag = gag; }
};

// The implicit viscous step: with p.ax..az holding the other accelerations, v* = v + dt a, solve
// A v = b, then add (L v)_i to the acceleration of every free particle (momentum exact; it is the
// solution plus the final residual). A solve that did not converge adds (v - v*) / dt instead: its
// residual may be large, its iterate is bounded.
//
// The stopping test is |r| <= tolerance |v_ref|, v_ref the velocities before the solve (v* of the
// free particles, the prescribed ones of the others), not |b|: the velocity the step produces is
// v = x + r = x_exact + (I - A^-1) r, and A >= I, so its error is at most |r| whatever mu is. b is
// no measure of it: next to a gripped particle b holds the coupling dt s_ij (v_j . x_ij) x_ij,
// which grows as mu dt / (rho h^2) (1e6 |v_j| at 1e8 Pa s) and cancels in the solution; |r| <= tol
// |b| then let velocity errors of tol 1e6 |v_j| through. For the same reason the initial guess is
// never b.
//
// Initial guess: the best point, in A's energy norm, of the line x = v + c g, g = v* + w - v
// (w, with warm: the previous step's change x - v*, by particle id; rewritten with this step's).
// c = 1 is v* + w, right where viscosity changes little in a step; c = 0 is the current velocity,
// right in the stiff limit, where the solve takes back the step's kick dt a (gravity, pressure
// noise) and v* + w carries that kick's change since the last step, mu dt / (rho h^2) times
// amplified. c = g . (b - A v) / g . A g costs one more product with A; the residual
// b - A v - c A g goes to CG as given.
template <typename Real, typename Exec, typename Pairs>
CgResult viscosity_weiler2018(Exec& exec, const Pairs& pairs, const ParticleView<Real>& p,
                              const StepParams<Real>& sp, const WeilerBuffers& w,
                              Vec3Field<Real> warm, const CgSettings& settings) {
  const Vec3Field<double> x = w.cg.x, b = w.cg.b, r = w.cg.r, g = w.cg.d, ag = w.cg.z;
  Sym3* const block = w.block;
  std::uint8_t* const fixed = w.fixed;
  const WeilerPairCoeffs coeffs = w.pairs;
  const WeilerRows rows = w.rows;
  const double dt = sp.dt;
  const auto vstar_of = [=] GS_HD(int i) {
    return Vec3<double>{p.vx[i] + dt * p.ax[i], p.vy[i] + dt * p.ay[i], p.vz[i] + dt * p.az[i]};
  };
  // Prescribed velocities first (x and b), then the free rows, which read them; |v_ref|^2 on the
  // way.
  const auto add = [] GS_HD(double s, double t) { return s + t; };
  if (w.scalars == nullptr)
    throw std::logic_error("viscosity_weiler2018: the solve has no scalars (WeilerBuffers)");
  WeilerScalars* const sc = w.scalars;
  reduce_into(
      exec, "viscosity setup", p.n, 0.0,
      [=] GS_HD(int i) {
        fixed[i] =
            weiler_prescribed(p.flags[i]) || pressed_on_no_slip_wall(p, sp, i, vstar_of(i)) ? 1 : 0;
        if (!fixed[i]) return length_squared(vstar_of(i));
        const Vec3<double> v = weiler_prescribed_velocity(sp, p.flags[i]);
        x.set(i, v);
        b.set(i, v);
        g.set(i, Vec3<double>{});
        return length_squared(v);
      },
      add,
      [=] GS_HD(double ref2) {
        const double scale = std::sqrt(ref2);
        sc->cg.ss = scale * scale;
      });
  exec.parallel_for("viscosity setup", p.n, [=] GS_HD(int i) {
    const WeilerRow row = weiler_setup_row(pairs, p, sp, coeffs, rows, fixed, x, i);
    block[i] = row.block_inverse;
    if (fixed[i]) return;
    const Vec3<double> vs = vstar_of(i), vi{double(p.vx[i]), double(p.vy[i]), double(p.vz[i])};
    b.set(i, vs - row.known);
    x.set(i, vi);
    const int k = warm.x != nullptr ? p.id[i] : 0;
    g.set(i, warm.x != nullptr
                 ? vs - vi + Vec3<double>{double(warm.x[k]), double(warm.y[k]), double(warm.z[k])}
                 : vs - vi);
  });
  const WeilerSystem<Real, Pairs> system{pairs, p, sp, coeffs, rows, fixed};
  const WeilerApply<Real, Exec, Pairs> apply{exec, system};
  apply(x, r, CgIgnore{}, nullptr);  // A v, then b - A v
  apply(g, ag, WeilerLineProduct{sc}, nullptr);
  reduce_into(
      exec, "viscosity setup", p.n, 0.0,
      [=] GS_HD(int i) {
        const Vec3<double> ri = b.get(i) - r.get(i);
        r.set(i, ri);
        return dot(g.get(i), ri);
      },
      add, [=] GS_HD(double gr) { sc->c = sc->gag > 0 ? gr / sc->gag : 0; });
  exec.parallel_for("viscosity setup", p.n, [=] GS_HD(int i) {
    const double c = sc->c;
    x.set(i, x.get(i) + c * g.get(i));
    r.set(i, r.get(i) - c * ag.get(i));
  });
  // Block Jacobi, plus the coarse level's rigid motions where it is on (rebuilt every
  // kRebuildSteps solves, or when the backend asks: core/rigid_aggregates_vanek1996.h).
  RigidAggregates* const coarse = w.coarse && w.coarse->on ? w.coarse : nullptr;
  CoarseView cv;
  if (coarse) {
    if (coarse->rebuild || coarse->age >= kRebuildSteps)
      rebuild_rigid_aggregates(exec, *coarse, pairs, p, dt, WeilerCoeffAt<Real>{coeffs, p, sp},
                               fixed);
    ++coarse->age;
    if constexpr (!kHasGroups<Exec>) group_rigid_aggregates(exec, *coarse, p, fixed);
    cv = {coarse->grid, coarse->buf.aggregate_of_id, coarse->buf.center, coarse->buf.e};
  }
  const bool two_level = coarse != nullptr;
  const auto precondition = [=] GS_HD(int i, const Vec3<double>& ri) {
    const Vec3<double> zi = block[i] * ri;
    return two_level && !fixed[i] ? zi + cv.prolong(p, i) : zi;
  };
  run_fused(
      exec, "viscosity cg", p.n,
      WeilerCg<Real, Pairs, decltype(precondition)>{system, coarse ? *coarse : RigidAggregates{},
                                                    w.cg, &sc->cg, precondition, settings});
  const CgScalars* const cg = &sc->cg;
  exec.parallel_for("viscosity apply", p.n, [=] GS_HD(int i) {
    // Held, frozen, gripped: the integrator sets their velocity (and their change is none).
    if (fixed[i]) {
      if (warm.x) {
        const int k = p.id[i];
        warm.x[k] = warm.y[k] = warm.z[k] = Real(0);
      }
      return;
    }
    const Vec3<double> change = x.get(i) - vstar_of(i);
    if (warm.x) {
      const int k = p.id[i];
      warm.x[k] = static_cast<Real>(change.x);
      warm.y[k] = static_cast<Real>(change.y);
      warm.z[k] = static_cast<Real>(change.z);
    }
    // (L v)_i, or the iterate where CG stopped short.
    const Vec3<double> a =
        cg->converged() ? weiler_laplacian(pairs, p, sp, coeffs, x, i) : (1 / dt) * change;
    p.ax[i] += static_cast<Real>(a.x);
    p.ay[i] += static_cast<Real>(a.y);
    p.az[i] += static_cast<Real>(a.z);
  });
  return cg_result(read_value(exec, cg));
}

}  // namespace gs

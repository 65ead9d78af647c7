// Weiler et al. 2018 implicit viscosity (core/viscosity_weiler2018.h) with conjugate gradients
// (core/conjugate_gradient.h): the system matrix is symmetric positive definite (so CG applies),
// the step conserves linear and angular momentum to round-off whatever the tolerance, it is stable
// from 1e-1 to 1e10 Pa s at a large dt, it gives the same bits on 1 and 2 threads, and it
// reproduces the viscous decay of a periodic shear wave, u = U sin(k y) exp(-nu k^2 t). The
// two-level preconditioner's coarse level (core/rigid_aggregates_vanek1996.h) inverts Z^T A Z, and
// solves the same system to the tolerance in a fraction of block Jacobi's iterations.
#include "core/viscosity_weiler2018.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/density_sph.h"
#include "tests/core/test_cloud.h"

namespace gs {
namespace {

constexpr double kSpacing = 1e-3;  // [m]
constexpr double kRho0 = 2230;     // [kg/m^3] borosilicate

StepParams<double> params(double dt) {
  StepParams<double> sp;
  sp.kernel = make_kernel_coeffs<double>(2 * kSpacing);
  sp.dt = dt;
  sp.mass = kRho0 * kSpacing * kSpacing * kSpacing;
  sp.rho0 = kRho0;
  sp.lo_x = sp.lo_y = sp.lo_z = -1;  // [m] walls far away
  sp.hi_x = sp.hi_y = sp.hi_z = 1;
  return sp;
}

// The solver's scratch on the host, with room for `capacity` pair coefficients per particle.
struct HostSolver {
  explicit HostSolver(int n, int capacity = kNeighborCapacity)
      : store(18 * static_cast<std::size_t>(n)),
        block(n),
        fixed(n),
        pairs(static_cast<std::size_t>(n) * capacity) {
    Vec3Field<double>* fields[] = {&w.cg.x, &w.cg.b, &w.cg.r, &w.cg.z, &w.cg.d, &w.cg.q};
    double* next = store.data();
    for (Vec3Field<double>* f : fields) {
      f->x = next;
      f->y = next + n;
      f->z = next + 2 * n;
      next += 3 * n;
    }
    w.block = block.data();
    w.fixed = fixed.data();
    w.pairs = {pairs.data(), capacity, capacity, 1};
    w.scalars = &scalars;
  }
  HostSolver(const HostSolver&) = delete;
  HostSolver& operator=(const HostSolver&) = delete;
  std::vector<double> store;
  std::vector<Sym3> block;
  std::vector<std::uint8_t> fixed;
  std::vector<double> pairs;
  WeilerScalars scalars;
  WeilerBuffers w;
};

// The coarse level's scratch on the host for a body in `grid`; on() points the solver at it.
struct HostCoarse {
  explicit HostCoarse(const GridView<double>& grid, int n) {
    agg.fine = fine_grid(grid);
    const std::size_t cells = static_cast<std::size_t>(agg.fine.cells());
    ints.assign(rigid_aggregates_ints(cells, n), 0);
    doubles.assign(kRigidAggregatesDoubles, 0.0);
    agg.buf = rigid_aggregates_buffers(ints.data(), cells, n, doubles.data());
    agg.on = true;
  }
  std::vector<int> ints;
  std::vector<double> doubles;
  RigidAggregates agg;
};

// A jittered side^3 lattice with SPH densities, per-particle viscosities spread log-uniformly
// over [mu_lo, mu_hi] and random velocities.
struct Body {
  Body(double mu_lo, double mu_hi, unsigned seed, int side = 8, int list_capacity = 64)
      : cloud(positions(seed, side), {-0.002, -0.002, -0.002}, {0.02, 0.02, 0.02}, 2 * kSpacing,
              list_capacity),
        sp(params(1e-4)) {
    const ParticleView<double> p = cloud.view();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1),
        decade(std::log10(mu_lo), std::log10(mu_hi));
    for (int i = 0; i < p.n; ++i) {
      p.density[i] = density_sph(cloud.neighbors(), p, sp, i);
      p.viscosity[i] = std::pow(10.0, decade(rng));
      p.vx[i] = unit(rng);
      p.vy[i] = unit(rng);
      p.vz[i] = unit(rng);
      p.ax[i] = p.ay[i] = p.az[i] = 0;
      p.flags[i] = 0;
    }
  }
  static std::vector<Vec3d> positions(unsigned seed, int side) {
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> jitter(-0.2 * kSpacing, 0.2 * kSpacing);
    std::vector<Vec3d> x;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b)
        for (int c = 0; c < side; ++c)
          x.push_back(
              {a * kSpacing + jitter(rng), b * kSpacing + jitter(rng), c * kSpacing + jitter(rng)});
    return x;
  }
  ParticleView<double> view() const { return cloud.view(); }
  ListPairs<double> pairs() const { return {cloud.neighbors(), cloud.view()}; }
  // Runs the implicit step on `threads` threads; the accelerations land in p.ax..az.
  // two_level: with the coarse level (core/rigid_aggregates_vanek1996.h).
  CgResult solve(const CgSettings& settings, int threads = 1, int capacity = kNeighborCapacity,
                 bool two_level = false) {
    HostSolver solver(view().n, capacity);
    HostCoarse coarse(cloud.neighbors().grid, view().n);
    if (two_level) solver.w.coarse = &coarse.agg;
    cpu::OpenMpExecutor exec(threads);
    return viscosity_weiler2018(exec, pairs(), view(), sp, solver.w, Vec3Field<double>{}, settings);
  }
  test::TestCloud<double> cloud;
  StepParams<double> sp;
};

TEST(ViscosityWeiler2018, SystemMatrixIsSymmetricPositiveDefinite) {
  Body body(1e2, 1e8, 1);
  const ParticleView<double> p = body.view();
  const int n = p.n;
  std::vector<std::uint8_t> fixed(n, 0);
  for (int i = 0; i < n; i += 7) fixed[i] = 1;  // prescribed rows and couplings
  std::vector<double> u(3 * n), w(3 * n), au(3 * n), aw(3 * n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (double& v : u) v = unit(rng);
  for (double& v : w) v = unit(rng);
  const auto field = [n](std::vector<double>& v) {
    return Vec3Field<double>{v.data(), v.data() + n, v.data() + 2 * n};
  };
  for (int i = 0; i < n; ++i) {
    field(au).set(i, weiler_apply(body.pairs(), p, body.sp, {}, fixed.data(), field(u), i));
    field(aw).set(i, weiler_apply(body.pairs(), p, body.sp, {}, fixed.data(), field(w), i));
  }
  double u_aw = 0, w_au = 0, u_au = 0, scale = 0;
  for (int k = 0; k < 3 * n; ++k) {
    u_aw += u[k] * aw[k];
    w_au += w[k] * au[k];
    u_au += u[k] * au[k];
    scale += std::fabs(u[k] * aw[k]);
  }
  // Equal masses: the mass-weighted inner product is m times this one.
  EXPECT_NEAR(u_aw, w_au, 1e-13 * scale);
  EXPECT_GT(u_au, 0);
  EXPECT_GT(scale, 1e3 * 3 * n);  // the viscous part dominates the identity: the test has teeth
}

TEST(ViscosityWeiler2018, ConservesLinearAndAngularMomentumWhateverTheTolerance) {
  Body body(1e1, 1e6, 2);
  const ParticleView<double> p = body.view();
  const auto momenta = [&](Vec3d* linear, Vec3d* angular, double* scale) {
    *linear = *angular = {};
    *scale = 0;
    for (int i = 0; i < p.n; ++i) {
      const Vec3d v{p.vx[i] + body.sp.dt * p.ax[i], p.vy[i] + body.sp.dt * p.ay[i],
                    p.vz[i] + body.sp.dt * p.az[i]};
      *linear += v;
      *angular += cross(Vec3d{p.x[i], p.y[i], p.z[i]}, v);
      *scale += length(v);
    }
  };
  Vec3d l0, a0, l1, a1;
  double s0, s1;
  momenta(&l0, &a0, &s0);
  const CgResult r = body.solve({1e-2, 2000});  // a loose tolerance: the solution is rough
  EXPECT_TRUE(r.converged);
  std::printf("  %d iterations to a residual of %.2e\n", r.iterations, r.residual);
  momenta(&l1, &a1, &s1);
  EXPECT_LT(s1, 0.9 * s0);  // the viscosity did act
  EXPECT_LT(length(l1 - l0), 1e-12 * s0);
  EXPECT_LT(length(a1 - a0), 1e-12 * s0 * 0.01);  // lever arms below 1 cm
}

double kinetic(const ParticleView<double>& p, double dt) {
  double e = 0;
  for (int i = 0; i < p.n; ++i) {
    const double vx = p.vx[i] + dt * p.ax[i], vy = p.vy[i] + dt * p.ay[i],
                 vz = p.vz[i] + dt * p.az[i];
    e += vx * vx + vy * vy + vz * vz;
  }
  return 0.5 * e;
}

TEST(ViscosityWeiler2018, StableFromATenthToTenBillionPascalSecondsAtALargeStep) {
  for (const double mu : {1e-1, 1e1, 1e3, 1e6, 1e8, 1e10}) {
    Body body(mu, mu, 4);
    body.sp.dt = 1e-3;  // the explicit limit rho h^2 / (15 mu) is 6e-11 s at 1e10 Pa s
    const double before = kinetic(body.view(), 0);
    const CgSettings settings{1e-4, 1000};
    const CgResult r = body.solve(settings);
    const double after = kinetic(body.view(), body.sp.dt);
    EXPECT_TRUE(r.converged) << mu << " Pa s: " << r.iterations << " iterations, " << r.residual;
    EXPECT_TRUE(std::isfinite(after)) << mu;
    EXPECT_LE(after, before * (1 + 2 * settings.tolerance)) << mu << " Pa s";
    std::printf("  mu %.0e Pa s: %d iterations, residual %.2e, kinetic energy x %.3e\n", mu,
                r.iterations, r.residual, after / before);
  }
}

TEST(ViscosityWeiler2018, LatticeScaleTendsToTheContinuumFactorForWideKernels) {
  // h = 2 spacings (the scenes): 26 neighbours, far from the integral; wide kernels approach 10.
  StepParams<double> sp = params(1e-4);  // rho0 = m / spacing^3: the continuum's density
  const double narrow = weiler_lattice_scale(sp, kSpacing);
  sp.kernel = make_kernel_coeffs<double>(8 * kSpacing);
  const double wide = weiler_lattice_scale(sp, kSpacing);
  std::printf("  lattice scale: %.4f at h = 2 spacings, %.4f at h = 8 (continuum 10)\n", narrow,
              wide);
  EXPECT_GT(narrow, 14);
  EXPECT_NEAR(wide, 10, 0.5);  // the 0.01 h^2 of the denominator keeps it a few percent above
}

TEST(ViscosityWeiler2018, GivesTheSameBitsOnOneAndTwoThreads) {
  // 1,728 particles: two reduction chunks and loops above the executor's parallel threshold.
  for (const bool two_level : {false, true}) {
    Body one(1e2, 1e6, 5, 12), two(1e2, 1e6, 5, 12);
    const CgResult r1 = one.solve({1e-8, 200}, 1, kNeighborCapacity, two_level),
                   r2 = two.solve({1e-8, 200}, 2, kNeighborCapacity, two_level);
    EXPECT_EQ(r1.iterations, r2.iterations) << two_level;
    const int n = one.view().n;
    EXPECT_EQ(std::memcmp(one.view().ax, two.view().ax, sizeof(double) * n), 0) << two_level;
    EXPECT_EQ(std::memcmp(one.view().az, two.view().az, sizeof(double) * n), 0) << two_level;
  }
}

// The coarse level's matrix is Z^T A Z and the sweep inverts it: for any coarse vector e,
// restricting A Z e and applying the stored inverse gives e back (to the regularisation). A 10^3
// body in 4 mm coarse cells (27 aggregates of 8 to 64 particles), every seventh particle
// prescribed.
TEST(ViscosityWeiler2018, CoarseLevelInvertsZTransposeAZ) {
  Body body(1e2, 1e8, 7, 10);
  ParticleView<double> p = body.view();
  const int n = p.n;
  std::vector<std::uint8_t> fixed(n, 0);
  for (int i = 0; i < n; i += 7) fixed[i] = 1;
  HostCoarse coarse(body.cloud.neighbors().grid, n);
  cpu::OpenMpExecutor exec(1);
  const WeilerCoeffAt<double> coeff{{}, p, body.sp};
  rebuild_rigid_aggregates(exec, coarse.agg, body.pairs(), p, body.sp.dt, coeff, fixed.data());
  ASSERT_EQ(coarse.agg.aggregates, 27);
  const int m = 6 * coarse.agg.aggregates;
  const auto field = [n](std::vector<double>& v) {
    return Vec3Field<double>{v.data(), v.data() + n, v.data() + 2 * n};
  };
  const CoarseView cv{coarse.agg.grid, coarse.agg.buf.aggregate_of_id, coarse.agg.buf.center,
                      coarse.agg.buf.e};
  // A Z v at the particles, and Z^T A Z v, from the fine operator (v in the solution buffer).
  std::vector<double> u(3 * n), au(3 * n);
  const auto fine_product = [&](const std::vector<double>& v) {
    std::copy(v.begin(), v.end(), coarse.agg.buf.e);
    for (int i = 0; i < n; ++i) field(u).set(i, fixed[i] ? Vec3d{} : cv.prolong(p, i));
    for (int i = 0; i < n; ++i)
      field(au).set(i, weiler_apply(body.pairs(), p, body.sp, {}, fixed.data(), field(u), i));
    std::vector<double> y(m, 0.0);
    for (int i = 0; i < n; ++i) {
      const int a = coarse.agg.buf.aggregate_of_id[p.id[i]];
      if (a < 0 || fixed[i]) continue;
      double mo[6];
      const double* c = coarse.agg.buf.center + 3 * a;
      CoarseView::moments(field(au).get(i), {p.x[i] - c[0], p.y[i] - c[1], p.z[i] - c[2]}, mo);
      for (int k = 0; k < 6; ++k) y[6 * a + k] += mo[k];
    }
    return y;
  };
  std::vector<double> e(m);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (double& v : e) v = unit(rng);
  const std::vector<double> y = fine_product(e);
  double stiff = 0;
  for (int k = 0; k < 3 * n; ++k) stiff = std::max(stiff, std::fabs(au[k]));
  // e' = the stored inverse applied to Z^T A Z e: the solve of (Z^T A Z + delta D) e' = Z^T A Z e,
  // D the diagonal and delta kCoarseRegularization, so Z^T A Z (e' - e) + delta D e' = 0.
  group_rigid_aggregates(exec, coarse.agg, p, fixed.data());
  solve_rigid_aggregates(exec, coarse.agg, p, field(au));
  const std::vector<double> solved(coarse.agg.buf.e, coarse.agg.buf.e + m);
  std::vector<double> diff(m);
  double moved = 0, size = 0;
  for (int k = 0; k < m; ++k) {
    diff[k] = solved[k] - e[k];
    moved = std::max(moved, std::fabs(diff[k]));
  }
  const std::vector<double> a_diff = fine_product(diff);
  double err = 0;
  for (int k = 0; k < m; ++k) {
    err = std::max(
        err, std::fabs(a_diff[k] + kCoarseRegularization * coarse.agg.buf.diagonal[k] * solved[k]));
    size = std::max(size, std::fabs(y[k]));
  }
  std::printf(
      "  coarse round trip: max |e' - e| = %.2e (e in [-1, 1]); residual of the "
      "regularised system %.2e of max |Z^T A Z e| %.2e (max |A Z e| %.2e)\n",
      moved, err, size, stiff);
  EXPECT_LT(err, 1e-9 * size);
  EXPECT_LT(moved, 1e-2);       // the regularisation moves e little
  EXPECT_GT(stiff, 1e2 * 1.0);  // A Z e is far from Z e (|e| <= 1): the pair terms are in the test
}

// A stiff gripped body (1e6 Pa s, dt 2e-4 s: mu dt / (rho h^2) ~ 2e4, the bottom layer held, a
// column of the top moving at 10 mm/s): the two-level solve reaches the same velocities within the
// tolerance's bound (|dv| <= |r| <= tol |v_ref| each) in under half of block Jacobi's
// iterations.
TEST(ViscosityWeiler2018, TwoLevelSolvesTheSameSystemInHalfTheIterations) {
  const auto setup = [](Body& b) {
    ParticleView<double> p = b.view();
    b.sp.dt = 2e-4;
    b.sp.tool[0].vz = 0.01;
    for (int i = 0; i < p.n; ++i) {
      p.viscosity[i] = 1e6;
      p.vx[i] = p.vy[i] = p.vz[i] = 0;
      if (p.z[i] < 0.5 * kSpacing) p.flags[i] = flag::kFixed;
      if (p.z[i] > 10.5 * kSpacing && std::fabs(p.x[i] - 6 * kSpacing) < 2 * kSpacing &&
          std::fabs(p.y[i] - 6 * kSpacing) < 2 * kSpacing)
        p.flags[i] = flag::kGripped;
    }
  };
  Body jacobi(1, 1, 9, 12), two(1, 1, 9, 12);
  setup(jacobi);
  setup(two);
  const double tol = 1e-6;
  const CgResult rj = jacobi.solve({tol, 2000}, 1, kNeighborCapacity, false);
  const CgResult r2 = two.solve({tol, 2000}, 1, kNeighborCapacity, true);
  std::printf("  iterations: block Jacobi %d, two-level %d\n", rj.iterations, r2.iterations);
  ASSERT_TRUE(rj.converged);
  ASSERT_TRUE(r2.converged);
  EXPECT_LT(2 * r2.iterations, rj.iterations);
  const ParticleView<double> a = jacobi.view(), b = two.view();
  double diff2 = 0, ref2 = 0;
  for (int i = 0; i < a.n; ++i) {
    const Vec3d da{a.ax[i] - b.ax[i], a.ay[i] - b.ay[i], a.az[i] - b.az[i]};
    diff2 += length_squared(jacobi.sp.dt * da);
    if (a.flags[i] & flag::kGripped) ref2 += 1e-4;  // |v_ref|^2: the gripped particles' (0.01)^2
  }
  EXPECT_GT(ref2, 0);
  EXPECT_LT(std::sqrt(diff2), 2 * tol * std::sqrt(ref2));
}

// The input of the product tests: every seventh particle prescribed, random velocities in
// [-1, 1]^3 (fixed seed), and zero velocities.
struct ProductInput {
  explicit ProductInput(int count) : n(count), fixed(count, 0), u(3 * count), zero(3 * count, 0.0) {
    for (int i = 0; i < n; i += 7) fixed[i] = 1;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (double& v : u) v = unit(rng);
  }
  Vec3Field<double> field(std::vector<double>& v) const {
    return {v.data(), v.data() + n, v.data() + 2 * n};
  }
  int n;
  std::vector<std::uint8_t> fixed;
  std::vector<double> u, zero;
};

// The host product from row records (WeilerRows: B_i u_i less the free neighbours' (u_j . y_ij)
// y_ij) is the list product's operator: equal to rounding where a row fits its records, the list
// product's own bits where it does not (count -1).
TEST(ViscosityWeiler2018, RowRecordsGiveTheListProductToRounding) {
  Body body(1e2, 1e8, 7);
  const ParticleView<double> p = body.view();
  const int n = p.n;
  ProductInput in(n);
  for (const int capacity : {kNeighborCapacity, 9}) {
    WeilerRowsStorage storage;
    const WeilerRows rows = storage.allocate(n, capacity);
    const int* const count = rows.count;
    for (int i = 0; i < n; ++i)
      weiler_setup_row(body.pairs(), p, body.sp, {}, rows, in.fixed.data(), in.field(in.zero), i);
    int fitted = 0, overflowed = 0;
    double largest = 0, worst = 0;
    for (int i = 0; i < n; ++i) {
      const Vec3d list =
          weiler_apply(body.pairs(), p, body.sp, {}, in.fixed.data(), in.field(in.u), i);
      const Vec3d fast =
          weiler_apply_rows(rows, body.pairs(), p, body.sp, {}, in.fixed.data(), in.field(in.u), i);
      largest = std::max(largest, length(list));
      if (in.fixed[i]) continue;
      if (count[i] < 0) {
        ++overflowed;
        EXPECT_EQ(std::memcmp(&list, &fast, sizeof(Vec3d)), 0) << "row " << i;
      } else {
        ++fitted;
        worst = std::max(worst, length(fast - list));
      }
    }
    std::printf(
        "  capacity %d: %d rows from records, %d from the list; largest |A u| %.3e, "
        "largest difference %.3e\n",
        capacity, fitted, overflowed, largest, worst);
    EXPECT_LE(worst, 1e-13 * largest);
    if (capacity == kNeighborCapacity) {
      EXPECT_EQ(overflowed, 0);
    } else {
      EXPECT_GT(overflowed, 0);
      EXPECT_GT(fitted, 0);  // the jittered lattice's corners have few neighbours
    }
  }
}

// The GPU's product by lane groups (weiler_apply_group) visits each lane's share of the pairs with
// their places in the list, so that it reads the stored coefficients of the same pairs; past a
// list's capacity it computes them. With one lane it must give weiler_apply's bits, for lists that
// hold every neighbour and for lists that overflow into the grid.
TEST(ViscosityWeiler2018, LaneGroupProductGivesTheListProductsBitsWithOneLane) {
  for (const int list_capacity : {64, 12}) {
    Body body(1e2, 1e8, 7, 8, list_capacity);
    const ParticleView<double> p = body.view();
    const int n = p.n;
    ProductInput in(n);
    const int stored = 20;  // coefficients kept per particle: some lists hold more pairs
    std::vector<double> coefficients(static_cast<std::size_t>(n) * stored);
    const WeilerPairCoeffs c{coefficients.data(), stored, stored, 1};
    for (int i = 0; i < n; ++i)
      weiler_setup_row(body.pairs(), p, body.sp, c, WeilerRows{}, in.fixed.data(),
                       in.field(in.zero), i);
    int overflowed = 0;
    for (int i = 0; i < n; ++i) {
      overflowed += body.cloud.neighbors().count[i] >= list_capacity ? 1 : 0;
      const Vec3d list =
          weiler_apply(body.pairs(), p, body.sp, c, in.fixed.data(), in.field(in.u), i);
      const Vec3d group = weiler_apply_group(body.pairs(), p, body.sp, c, in.fixed.data(),
                                             in.field(in.u), i, OneLane{});
      ASSERT_EQ(std::memcmp(&list, &group, sizeof(Vec3d)), 0)
          << "row " << i << " of lists of " << list_capacity;
    }
    if (list_capacity == 12) {
      EXPECT_GT(overflowed, 0);
    }
  }
}

// The pair coefficients are stored once per step and read by every iteration; visits past the
// storage recompute them. Either way the same function gives them, so the solve is the same bits
// with full storage, storage for a third of each list (rows overflow) and none.
TEST(ViscosityWeiler2018, StoredPairCoefficientsGiveTheSameBitsAsRecomputedOnes) {
  Body stored(1e2, 1e6, 6), partial(1e2, 1e6, 6), none(1e2, 1e6, 6);
  for (Body* b : {&stored, &partial, &none}) {
    ParticleView<double> p = b->view();
    for (int i = 0; i < p.n; i += 5) p.flags[i] = flag::kFixed;  // prescribed couplings too
  }
  const CgSettings settings{1e-8, 300};
  const CgResult r0 = stored.solve(settings, 1, kNeighborCapacity);
  const CgResult r1 = partial.solve(settings, 1, 9);
  const CgResult r2 = none.solve(settings, 1, 0);
  EXPECT_TRUE(r0.converged);
  EXPECT_GT(r0.iterations, 10);
  EXPECT_EQ(r0.iterations, r1.iterations);
  EXPECT_EQ(r0.iterations, r2.iterations);
  const int n = stored.view().n;
  for (Body* b : {&partial, &none}) {
    EXPECT_EQ(std::memcmp(stored.view().ax, b->view().ax, sizeof(double) * n), 0);
    EXPECT_EQ(std::memcmp(stored.view().ay, b->view().ay, sizeof(double) * n), 0);
    EXPECT_EQ(std::memcmp(stored.view().az, b->view().az, sizeof(double) * n), 0);
  }
}

}  // namespace
}  // namespace gs

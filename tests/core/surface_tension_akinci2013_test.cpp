// Akinci 2013 surface tension (core/surface_tension_akinci2013.h) on a free drop: no gravity, heat
// or tools, constant viscosity (physics.viscosity.constant), the explicit viscous force, the
// defaults' offset surface detection. Linear theory: a slightly prolate drop's l = 2 shape mode
// decays at (20/19) sigma / (mu R) in the Stokes regime (the drop-in-vacuum limit of Rallison
// 1980's 40 (lambda + 1) / ((2 lambda + 3)(19 lambda + 16)) sigma / (mu_out R); Lamb 1932 sec.
// 355). Measured here (docs/physics.md): at the default support h = 2 spacings the drop relaxes at
// 0.24 of that rate and then stops, held by the particle lattice as by a soft solid, while its
// static surface tension (the Laplace pressure) is right; at h = 3 spacings it rounds all the way.
#include "core/surface_tension_akinci2013.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/initial_state.h"
#include "core/step.h"
#include "core/step_params.h"
#include "tests/core/test_cloud.h"

namespace gs {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpacing = 1e-3;  // [m]
constexpr double kSigma = 0.3;     // [N/m]
constexpr double kMu = 10.0;       // [Pa s]
constexpr double kDensity = 2230;  // [kg/m^3]
constexpr double kDt = 5e-5;       // [s] explicit viscous limit rho0 h^2 / (15 mu) = 6.0e-5 s
constexpr double kSound = 3.0;     // [m/s] the default; 2 sigma / R compresses by 4e-3

// support_ratio: physics.smoothing_length_ratio (h over the spacing; 2, the default, or 3).
SimulationSetup drop_setup(SurfaceTensionModel model, double support_ratio = 2,
                           ViscositySolver solver = ViscositySolver::kExplicit) {
  SimulationSetup s;
  s.physics.viscosity_solver = solver;
  s.physics.smoothing_length_ratio = support_ratio;
  s.body.spacing = kSpacing;
  s.material.density = kDensity;
  s.material.surface_tension = kSigma;
  s.physics.surface_tension_model = model;
  s.physics.gravity = s.physics.heat = s.physics.tweezers = false;
  s.physics.viscosity_constant = kMu;
  s.physics.speed_of_sound = kSound;
  s.physics.domain_min = {-1, -1, -1};
  s.physics.domain_max = {1, 1, 1};
  s.solver.dt = kDt;
  return s;
}

// Lattice sites inside the spheroid of semi-axes c = R (1 + eps) along z and R (1 + eps)^(-1/2)
// across (the volume of the sphere of radius R = d/2 spacings): the l = 2 mode of amplitude ~eps
// on an undeformed lattice.
std::vector<Vec3d> prolate_drop(int d, double eps) {
  std::vector<Vec3d> x;
  const int m = d + 4;
  const double c = 0.5 * (m - 1), R = 0.5 * d * kSpacing;
  const double az = R * (1 + eps), ax = R / std::sqrt(1 + eps);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const Vec3d r{(i - c) * kSpacing, (j - c) * kSpacing, (k - c) * kSpacing};
        if ((r.x * r.x + r.y * r.y) / (ax * ax) + r.z * r.z / (az * az) < 1) x.push_back(r);
      }
  return x;
}

// The drop and its step.
struct Drop {
  Drop(const std::vector<Vec3d>& x, SurfaceTensionModel model, double support_ratio = 2,
       ViscositySolver solver = ViscositySolver::kExplicit)
      : setup(drop_setup(model, support_ratio, solver)),
        sp(make_step_params<double>(setup, rest_density(setup))),
        // h = 3 spacings: ~120 neighbours, more where the cohesion compresses the drop
        cloud(x, {-0.03, -0.03, -0.03}, {0.03, 0.03, 0.03}, support_radius(setup),
              support_ratio > 2 ? 256 : 64) {
    const ParticleView<double> p = cloud.view();
    for (int i = 0; i < p.n; ++i) p.temperature[i] = 1500;
    if (solver == ViscositySolver::kImplicit)
      cloud.allocate_viscosity_solver(
          {setup.physics.viscosity_tolerance, setup.physics.viscosity_max_iterations});
  }
  void run(int steps) {
    for (int k = 0; k < steps; ++k) step(cloud.exec(), cloud.buffers(), sp);
  }
  // (I_zz - (I_xx + I_yy) / 2) / tr I of the second moments about the centre: 3 eps / 2 for small
  // eps.
  double l2_amplitude() const {
    const ParticleView<double> p = cloud.view();
    Vec3d c;
    for (int i = 0; i < p.n; ++i) c = c + Vec3d{p.x[i], p.y[i], p.z[i]} * (1.0 / p.n);
    double xx = 0, yy = 0, zz = 0;
    for (int i = 0; i < p.n; ++i) {
      xx += (p.x[i] - c.x) * (p.x[i] - c.x);
      yy += (p.y[i] - c.y) * (p.y[i] - c.y);
      zz += (p.z[i] - c.z) * (p.z[i] - c.z);
    }
    return (zz - 0.5 * (xx + yy)) / (xx + yy + zz);
  }
  Vec3d momentum() const {
    const ParticleView<double> p = cloud.view();
    Vec3d m;
    for (int i = 0; i < p.n; ++i) m = m + Vec3d{p.vx[i], p.vy[i], p.vz[i]} * sp.mass;
    return m;
  }
  double max_speed() const {
    const ParticleView<double> p = cloud.view();
    double v = 0;
    for (int i = 0; i < p.n; ++i)
      v = std::fmax(v, std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]));
    return v;
  }
  SimulationSetup setup;
  StepParams<double> sp;
  test::TestCloud<double> cloud;
};

// Runs `drop` to step `start`, samples ln of its l = 2 amplitude every `every` steps through
// step `end` and returns the least-squares slope [1/s] (minus the decay rate). With `twin`, the
// same drop stretched by half as much, the amplitude sampled is the difference of the two: the
// part of the response linear in the stretch (docs/physics.md: a drift that does not scale with
// it, toward an oblate drop, is cancelled).
double l2_log_slope(Drop& drop, int start, int end, int every, Drop* twin = nullptr) {
  const auto run = [&](int steps) {
    drop.run(steps);
    if (twin != nullptr) twin->run(steps);
  };
  run(start);
  double st = 0, sy = 0, stt = 0, sty = 0;
  int k = 0;
  for (int n = start; n <= end; n += every) {
    const double amplitude = drop.l2_amplitude() - (twin ? twin->l2_amplitude() : 0.0);
    const double t = n * kDt, y = std::log(amplitude);
    st += t, sy += y, stt += t * t, sty += t * y, ++k;
    if (n < end) run(every);
  }
  return (k * sty - st * sy) / (k * stt - st * st);
}

double equivalent_radius(std::size_t n) {
  return std::cbrt(3.0 * static_cast<double>(n) / (4 * kPi)) * kSpacing;
}

// The measured l = 2 decay rate over (20/19) sigma / (mu R) of a drop d spacings across cut as a
// spheroid of eps = 0.15 from the lattice (an undeformed lattice: a stretched one springs back
// faster than any surface tension), by least squares of ln(amplitude) over [0.3, 0.6] / rate,
// after the start-up (the surface layer settles within ~0.1 / rate).
double relative_decay_rate(int d, SurfaceTensionModel model, double support_ratio = 2,
                           ViscositySolver solver = ViscositySolver::kExplicit,
                           bool surface_tension = true) {
  const std::vector<Vec3d> x = prolate_drop(d, 0.15);
  const double R = equivalent_radius(x.size());
  const double rate = 20.0 / 19.0 * kSigma / (kMu * R);
  Drop drop(x, model, support_ratio, solver);
  if (!surface_tension) {
    drop.setup.physics.surface_tension = false;
    drop.sp = make_step_params<double>(drop.setup, rest_density(drop.setup));
  }
  const int every = 100;
  const int start = static_cast<int>(0.3 / rate / kDt) / every * every;
  const int end = static_cast<int>(0.6 / rate / kDt) / every * every;
  const double slope = l2_log_slope(drop, start, end, every);
  std::printf(
      "[ drop     ] %s, h = %.0f spacings, %s viscosity, %d across (R = %.2f mm, Oh = %.1f): "
      "l = 2 decay %.3f /s, (20/19) sigma / (mu R) = %.3f /s, ratio %.3f\n",
      !surface_tension                            ? "surface tension off"
      : model == SurfaceTensionModel::kAkinci2013 ? "akinci2013"
                                                  : "morris2000",
      support_ratio, solver == ViscositySolver::kExplicit ? "explicit" : "implicit", d, R * 1e3,
      kMu / std::sqrt(kDensity * kSigma * R), -slope, rate, -slope / rate);
  return -slope / rate;
}

bool slow_tests() {
  const char* v = std::getenv("GLASSSIM_SLOW_TESTS");
  return v != nullptr && v[0] == '1';
}

// What is true today (docs/physics.md): Akinci rounds the drop at 0.24 of the linear rate
// (measured 0.238 at 16 across, 0.235 at 24), a factor that does not shrink with resolution;
// Morris's CSF leaves it as it is once the surface layer has settled (measured -0.02: no particle
// keeps the density flag and its colour field is uniform on a settled free surface).
TEST(SurfaceTensionAkinci2013, RoundsAProlateDropThatMorrisLeavesAsItIs) {
  if (!slow_tests()) GTEST_SKIP() << "slow: GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  const double at16 = relative_decay_rate(16, SurfaceTensionModel::kAkinci2013);
  EXPECT_GT(at16, 0.18);
  EXPECT_LT(at16, 0.30);
  EXPECT_NEAR(relative_decay_rate(24, SurfaceTensionModel::kAkinci2013), at16, 0.03);
  EXPECT_LT(relative_decay_rate(16, SurfaceTensionModel::kMorris2000), 0.05);
}

// The largest particle speed of a lattice sphere d across at rest (no gravity) over [0.1, 0.15] s,
// after its outer layer has settled, with the model's surface tension or none.
double late_max_speed(int d, bool surface_tension) {
  Drop drop(prolate_drop(d, 0.0), SurfaceTensionModel::kAkinci2013);
  if (!surface_tension) {
    drop.setup.physics.surface_tension = false;
    drop.sp = make_step_params<double>(drop.setup, rest_density(drop.setup));
  }
  drop.run(static_cast<int>(0.1 / kDt));
  double v = 0;
  for (int k = 0; k < 10; ++k) {
    drop.run(static_cast<int>(0.005 / kDt));
    v = std::fmax(v, drop.max_speed());
  }
  std::printf("[ at rest  ] %d across, surface tension %s: max speed over [0.1, 0.15] s %.3g m/s\n",
              d, surface_tension ? "akinci2013" : "off", v);
  return v;
}

// A body at rest stays at rest: after its outer layer has settled, a sphere's particles move at
// well under the capillary speed sigma / mu (0.03 m/s), and Akinci's forces add no spurious
// currents of their own to those of the WCSPH free surface (docs/physics.md: measured).
TEST(SurfaceTensionAkinci2013, ADropAtRestStaysAtRest) {
  if (!slow_tests()) GTEST_SKIP() << "slow: GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  const double with = late_max_speed(16, true), without = late_max_speed(16, false);
  EXPECT_LT(with, 0.2 * kSigma / kMu);
  EXPECT_LT(with, 1.2 * without);
}

// Pair terms antisymmetric: the total momentum of a free drop stays zero to rounding, while its
// particles move at up to ~1e-3 m/s.
TEST(SurfaceTensionAkinci2013, FreeDropConservesMomentum) {
  Drop drop(prolate_drop(10, 0.2), SurfaceTensionModel::kAkinci2013);
  drop.run(200);
  const Vec3d m = drop.momentum();
  const double scale = drop.sp.mass * drop.cloud.view().n * drop.max_speed();
  EXPECT_GT(drop.max_speed(), 1e-5);
  EXPECT_LT(std::sqrt(m.x * m.x + m.y * m.y + m.z * m.z), 1e-12 * scale);
}

// The virial stress of every pair force (WCSPH pressure and Akinci's two forces; the drop is at
// rest, so viscosity adds nothing), P_ab = (1/V) sum_pairs (x_i - x_j)_a F_ij,b over the pairs
// whose midpoint lies within `inner` of the centre, V that ball's volume (pressure positive).
// Densities, pressures and normals are recomputed at the current positions.
struct Stress {
  double p[3][3] = {};
  double mean() const { return (p[0][0] + p[1][1] + p[2][2]) / 3; }
  double deviator() const { return p[2][2] - 0.5 * (p[0][0] + p[1][1]); }  // P_zz - P_xx
};
Stress inner_stress(Drop& d, double inner) {
  d.cloud.sort();
  ParticleView<double> p = d.cloud.buffers().particles;
  const NeighborView<double> nb = d.cloud.neighbors();
  const auto records = neighbors_density_pass(d.cloud.exec(), p, nb, d.sp);
  color_temperature_pass(d.cloud.exec(), p, nb, d.sp, records);
  const SurfaceTensionAkinci2013::Params<double> q =
      SurfaceTensionAkinci2013::make<double>(d.setup);
  const KernelCoeffs<double>& k = d.sp.kernel;
  const double gamma = q.akinci ? q.gamma : 0;  // surface tension off: WCSPH's pressure alone
  const double m = d.sp.mass, cc = 32.0 / (kPi * std::pow(k.h, 9));
  Vec3d c;
  for (int i = 0; i < p.n; ++i) c = c + Vec3d{p.x[i], p.y[i], p.z[i]} * (1.0 / p.n);
  Stress s;
  for (int i = 0; i < p.n; ++i)
    for (int j = i + 1; j < p.n; ++j) {
      const double r[3] = {p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
      const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      const Vec3d mid{0.5 * (p.x[i] + p.x[j]) - c.x, 0.5 * (p.y[i] + p.y[j]) - c.y,
                      0.5 * (p.z[i] + p.z[j]) - c.z};
      if (r2 >= k.h2 || dot(mid, mid) >= inner * inner) continue;
      const double rr = std::sqrt(r2);
      const double pressure = -m * m * (p.pressure[i] + p.pressure[j]) /
                              (2 * p.density[i] * p.density[j]) * spiky_grad_factor(k, rr);
      const double kij = 2 * d.sp.rho0 / (p.density[i] + p.density[j]);
      const double coh = m * cc * SurfaceTensionAkinci2013::cohesion_shape(k, rr) / rr;
      const double dn[3] = {p.normal_x[i] - p.normal_x[j], p.normal_y[i] - p.normal_y[j],
                            p.normal_z[i] - p.normal_z[j]};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          s.p[a][b] += r[a] * (pressure * r[b] - m * gamma * kij * (coh * r[b] + dn[b]));
    }
  const double volume = 4.0 / 3 * kPi * inner * inner * inner;
  for (auto& row : s.p)
    for (double& v : row) v /= volume;
  return s;
}

// The drop's radius from its second moment, sqrt(5/3 <|x - c|^2>) (exact for a uniform ball).
double moment_radius(const Drop& d) {
  const ParticleView<double> p = d.cloud.view();
  Vec3d c;
  for (int i = 0; i < p.n; ++i) c = c + Vec3d{p.x[i], p.y[i], p.z[i]} * (1.0 / p.n);
  double sum = 0;
  for (int i = 0; i < p.n; ++i) {
    const Vec3d r = Vec3d{p.x[i], p.y[i], p.z[i]} - c;
    sum += dot(r, r);
  }
  return std::sqrt(5.0 / 3 * sum / p.n);
}

// Stretches the drop about its centre by 1 + e along z and 1/sqrt(1 + e) across (volume kept).
void stretch(Drop& d, double e) {
  const ParticleView<double> p = d.cloud.view();
  Vec3d c;
  for (int i = 0; i < p.n; ++i) c = c + Vec3d{p.x[i], p.y[i], p.z[i]} * (1.0 / p.n);
  const double across = 1 / std::sqrt(1 + e);
  for (int i = 0; i < p.n; ++i) {
    p.x[i] = c.x + (p.x[i] - c.x) * across;
    p.y[i] = c.y + (p.y[i] - c.y) * across;
    p.z[i] = c.z + (p.z[i] - c.z) * (1 + e);
  }
}

// The implicit viscosity solve (Weiler 2018) on the drop at h = 3 spacings (~120 neighbours,
// more than the 64 list slots of the backends; here 256): every solve converges and the free
// drop's momentum stays zero. Session 8's segfault here was the fixture's, not the solver's: the
// test cloud gave the step no solve scratch (WeilerBuffers), and the solve wrote through null at
// any support; the step now refuses such buffers.
TEST(SurfaceTensionAkinci2013, ImplicitViscositySolvesTheDropAtThreeSpacings) {
  Drop drop(prolate_drop(16, 0.15), SurfaceTensionModel::kAkinci2013, 3,
            ViscositySolver::kImplicit);
  for (int k = 0; k < 5; ++k) {
    drop.run(1);
    const CgResult r = drop.cloud.buffers().viscosity_result;
    EXPECT_TRUE(r.converged) << k;
    EXPECT_GT(r.iterations, 0) << k;
  }
  const Vec3d m = drop.momentum();
  EXPECT_GT(drop.max_speed(), 1e-6);
  EXPECT_LT(std::sqrt(dot(m, m)), 1e-10 * drop.sp.mass * drop.cloud.view().n * drop.max_speed());

  Drop bare(prolate_drop(6, 0.0), SurfaceTensionModel::kAkinci2013, 3);
  bare.sp.viscosity_implicit = true;  // a step told to solve, with no scratch allocated
  EXPECT_THROW(bare.run(1), std::logic_error);
}

// The static surface tension, separated from the dynamics: a lattice sphere d across settles for
// 0.1 s, then the mean virial pressure of all pair forces in its inner half (radius R/2, clear of
// the surface layer) is its Laplace pressure 2 sigma_eff / R. Measured at h = 2 spacings: 1.21 x
// 2 sigma / R at 16 across (R = 3.9 h: the surface is not flat on the kernel's scale), 1.002 at 24:
// the flat-face calibration of gamma (sigma_per_gamma) holds on the compressed drop.
// Then the lattice's resistance to a shape change: stretched by e = +-0.02 (volume kept), the
// settled drop answers with P_zz - P_xx = -k e, k = 1160 Pa at 16 across; a soft solid of shear
// modulus G = k / 3, whose elastic energy 1.5 G e^2 V is 12 x the surface energy the same
// stretch costs (sigma 4 pi R^2 0.4 e^2, the l = 2 area (l - 1)(l + 2) / (2 (2l + 1)) e^2): the
// lattice, not viscosity, sets the l = 2 rate.
TEST(SurfaceTensionAkinci2013, LaplacePressureOfADropAtRestAndTheLatticeStiffness) {
  if (!slow_tests()) GTEST_SKIP() << "slow: GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  for (const int d : {16, 24}) {
    Drop drop(prolate_drop(d, 0.0), SurfaceTensionModel::kAkinci2013);
    drop.run(static_cast<int>(0.1 / kDt));
    const double R = moment_radius(drop);
    const double laplace = inner_stress(drop, 0.5 * R).mean() / (2 * kSigma / R);
    double k = 0;
    for (const double e : {0.02, -0.02}) {
      stretch(drop, e);
      k -= inner_stress(drop, 0.5 * R).deviator() / e / 2;
      stretch(drop, 1 / (1 + e) - 1);
    }
    const double elastic_over_surface = 1.5 * (k / 3) * R / 3 / (kSigma * 0.4);
    std::printf(
        "[ laplace  ] %d across (R = %.2f mm): inner pressure %.3f x 2 sigma / R; lattice "
        "stiffness k = %.0f Pa, elastic / surface energy of a stretch %.1f\n",
        d, R * 1e3, laplace, k, elastic_over_surface);
    EXPECT_NEAR(laplace, 1.0, d == 16 ? 0.3 : 0.05) << d;
    if (d == 16) {
      EXPECT_GT(elastic_over_surface, 3);  // the limit the docs describe
    }
  }
}

// The calibration of gamma at h = 3 spacings (laplace_factor): a lattice sphere d across settles
// for 0.1 s with surface tension and, apart, without; the difference of their inner virial
// pressures (radius R/2) is Akinci's share of the Laplace pressure, which the calibrated gamma
// makes 2 sigma / R. Measured with laplace_factor(3) = 1.98: 0.973 at 24 across (the calibration
// point), 1.227 at 16 (R = 2.6 h: not flat on the kernel's scale; 1.21 at h = 2). Also times the
// settling against h = 2 spacings (the cost of h = 3: 2.7-2.8 x, 2 threads).
TEST(SurfaceTensionAkinci2013, LaplaceCalibrationAtThreeSpacings) {
  if (!slow_tests()) GTEST_SKIP() << "slow: GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  const int steps = static_cast<int>(0.1 / kDt);
  for (const int d : {16, 24}) {
    const std::vector<Vec3d> x = prolate_drop(d, 0.0);
    double pressure[2] = {}, seconds[2] = {}, R = 0;
    for (const bool on : {true, false}) {
      Drop drop(x, SurfaceTensionModel::kAkinci2013, 3);
      drop.setup.physics.surface_tension = on;
      drop.sp = make_step_params<double>(drop.setup, rest_density(drop.setup));
      const auto t0 = std::chrono::steady_clock::now();
      drop.run(steps);
      seconds[on ? 0 : 1] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (on) R = moment_radius(drop);
      pressure[on ? 0 : 1] = inner_stress(drop, 0.5 * R).mean();
    }
    Drop two(x, SurfaceTensionModel::kAkinci2013, 2);
    const auto t0 = std::chrono::steady_clock::now();
    two.run(steps);
    const double at2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double laplace = 2 * kSigma / R, share = (pressure[0] - pressure[1]) / laplace;
    std::printf(
        "[ calib 3h ] %d across (R = %.2f mm, %zu particles): inner pressure %.3f x 2 sigma / R, "
        "without surface tension %.3f x, Akinci's share %.3f x (laplace_factor(3) = %.3f); "
        "%d steps: h = 3 %.1f s, h = 2 %.1f s, cost x %.2f\n",
        d, R * 1e3, x.size(), pressure[0] / laplace, pressure[1] / laplace, share,
        SurfaceTensionAkinci2013::laplace_factor(3, true), steps, seconds[0], at2,
        seconds[0] / at2);
    EXPECT_NEAR(share, 1.0, d == 16 ? 0.3 : 0.05) << d;
  }
}

// The linear l = 2 decay rate of a free viscous drop at Oh^-2 = rho sigma R / mu^2 (its
// inertia): (20/19) sigma / (mu R) (1 + 0.146 Oh^-2), the slow root of the linearised
// Navier-Stokes problem to first order in Oh^-2 (tools/viscous-drop-rate; 1.008 x the Stokes rate
// at 16 across, 1.012 x at 24; the next order adds < 3e-4 there).
double linear_l2_rate(double R) {
  return 20.0 / 19.0 * kSigma / (kMu * R) * (1 + 0.146 * kDensity * kSigma * R / (kMu * kMu));
}

// A second drop with `d`'s setup and particles (positions, velocities) as they are now.
std::unique_ptr<Drop> twin_of(const Drop& d) {
  const ParticleView<double> p = d.cloud.view();
  std::vector<Vec3d> x(p.n);
  for (int i = 0; i < p.n; ++i) x[i] = {p.x[i], p.y[i], p.z[i]};
  auto twin = std::make_unique<Drop>(x, d.setup.physics.surface_tension_model,
                                     d.setup.physics.smoothing_length_ratio,
                                     d.setup.physics.viscosity_solver);
  twin->setup = d.setup;
  twin->sp = d.sp;
  const ParticleView<double> q = twin->cloud.view();
  for (int i = 0; i < q.n; ++i) {  // the twin sorted its particles: id is the index in x
    q.vx[i] = p.vx[q.id[i]], q.vy[i] = p.vy[q.id[i]], q.vz[i] = p.vz[q.id[i]];
  }
  return twin;
}

struct SmoothDecay {
  double ratio;    // the measured rate over linear_l2_rate
  double laplace;  // the settled drop's inner pressure over 2 sigma / R
};

// The l = 2 rate of a smooth spheroid at h = 3 spacings, implicit viscosity: a lattice sphere d
// across settles for 0.15 s under the step's own physics (its surface layer settled, its Laplace
// pressure built), is then stretched by e = 0.1 along z and 1/sqrt(1 + e) across (no staircase of
// a lattice cut; at h = 3 the lattice has no shear stiffness to spring back with), a twin of it by
// e = 0.05, and ln of the difference of their amplitudes (the response linear in e) is fitted over
// [0.1, 0.4] / rate, past the viscous start-up rho R^2 / mu (<= 0.08 / rate). tensile: the
// thesis's WCSPH pressure, negative below rho0; false: p >= 0 (physics.pressure.tensile).
SmoothDecay smooth_drop_decay(int d, bool tensile, bool surface_tension = true) {
  const std::vector<Vec3d> x = prolate_drop(d, 0.0);
  const double R = equivalent_radius(x.size()), rate = linear_l2_rate(R);
  Drop drop(x, SurfaceTensionModel::kAkinci2013, 3, ViscositySolver::kImplicit);
  drop.setup.physics.pressure_tensile = tensile;
  drop.setup.physics.surface_tension = surface_tension;
  // Settling at rest, with the explicit viscous force (the cheaper; the state at rest does not
  // depend on it), then the implicit solve for the decay.
  SimulationSetup settle = drop.setup;
  settle.physics.viscosity_solver = ViscositySolver::kExplicit;
  drop.sp = make_step_params<double>(settle, rest_density(settle));
  drop.run(static_cast<int>(0.15 / kDt));
  drop.sp = make_step_params<double>(drop.setup, rest_density(drop.setup));
  const double settled_R = moment_radius(drop);
  const double laplace = inner_stress(drop, 0.5 * settled_R).mean() / (2 * kSigma / settled_R);
  const std::unique_ptr<Drop> twin = twin_of(drop);
  stretch(drop, 0.1);
  stretch(*twin, 0.05);
  const int every = 50;
  const int start = static_cast<int>(0.1 / rate / kDt) / every * every;
  const int end = static_cast<int>(0.4 / rate / kDt) / every * every;
  const double slope = l2_log_slope(drop, start, end, every, twin.get());
  std::printf(
      "[ smooth   ] %s, %s pressure, h = 3 spacings, implicit viscosity, %d across (R = %.2f "
      "mm, Oh^-2 = %.3f; settled: inner pressure %.3f x 2 sigma / R): l = 2 decay (linear part) "
      "%.3f /s, linear theory %.3f /s, ratio %.3f\n",
      surface_tension ? "akinci2013" : "surface tension off", tensile ? "tensile" : "p >= 0", d,
      R * 1e3, kDensity * kSigma * R / (kMu * kMu), laplace, -slope, rate, -slope / rate);
  return {-slope / rate, laplace};
}

// The l = 2 rate at h = 3 spacings (docs/physics.md, session 10): a smooth spheroid, the implicit
// viscosity (Weiler 2018: within 5-15 % of Newtonian dissipation at h = 3; the explicit force
// dissipates ~0.5 of it and the drop relaxes 2.4 x too fast), no tensile pressure (the thesis's
// tensile WCSPH gives the free surface a tension of its own) and gamma calibrated for p >= 0
// (laplace_factor 2.10: the settled Laplace pressure 2 sigma / R at 24 across). Measured (CPU
// double, 1 thread): 0.963 at 16 across (settled Laplace pressure 1.13 x 2 sigma / R: R = 2.7 h,
// curved on the kernel's scale), 0.994 at 24 (1.001 x); 0.987-1.002 at 24 over windows within
// [0.05, 0.45] / rate. The fit of ln(amplitude) of the e = 0.1 drop alone gave 1.041 and 1.167
// with laplace_factor 1.98: a drift not scaling with e, toward oblate, -0.002 in amplitude by
// 0.15 s at 24 across (-0.0001 at 16), inflated it. The subtraction holds only roughly: pairs of
// smaller stretches give 0.940 / 1.028 (0.1, 0.025) and 0.893 / 1.097 (0.05, 0.025); 24 across
// is the closer in each. The tensile WCSPH surface alone: 0.457.
TEST(SurfaceTensionAkinci2013, RelaxesNearTheLinearRateAtThreeSpacings) {
  if (!slow_tests()) GTEST_SKIP() << "slow: GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  const SmoothDecay at16 = smooth_drop_decay(16, false), at24 = smooth_drop_decay(24, false);
  EXPECT_NEAR(at24.laplace, 1.0, 0.03);  // the calibration point of laplace_factor(3, false)
  EXPECT_NEAR(at16.ratio, 1.0, 0.07);
  EXPECT_NEAR(at24.ratio, 1.0, 0.03);
  EXPECT_LT(std::fabs(at24.ratio - 1), std::fabs(at16.ratio - 1));  // closer at 24 across
  // The tensile WCSPH surface alone, no surface tension model: a rate of its own.
  EXPECT_GT(smooth_drop_decay(16, true, false).ratio, 0.3);
}

// The viscous power sum_i m v_i . a_i of linear velocity fields on a lattice sphere 12 across,
// from the pair sums of the explicit force (Mueller 2003, (v_j - v_i) lap W_visc) and of the
// implicit solver's operator (Weiler 2018, (v_ij . x_ij) x_ij with the rest-lattice scale), against
// the dissipation -2 mu int D:D dV of a Newtonian fluid. Measured at h = 2 spacings: Mueller
// dissipates 0.51 of it in extension and in shear and damps a rigid rotation as much as a shear
// (its pair force is not central: at a free surface it is a Laplacian whose natural condition is
// dv/dn = 0, which a rotating drop violates); Weiler gives 1.03 in shear (the lattice scale is
// fitted to it), 2.27 in an extension along a lattice axis (26 neighbours: the cubic lattice's two
// shear responses differ) and nothing for rotation. On the settled drop 16 across: Mueller 0.45 /
// 0.45, Weiler 1.71 / 1.19; at h = 3 spacings Weiler 1.15 / 1.05.
TEST(SurfaceTensionAkinci2013, ViscousPowerOfLinearFlowsOnAFreeSphere) {
  Drop drop(prolate_drop(12, 0.0), SurfaceTensionModel::kAkinci2013);
  inner_stress(drop, 0);  // densities at the lattice positions
  const ParticleView<double> p = drop.cloud.view();
  const KernelCoeffs<double>& k = drop.sp.kernel;
  const double m = drop.sp.mass, R = moment_radius(drop), volume = 4.0 / 3 * kPi * R * R * R;
  Vec3d c;
  for (int i = 0; i < p.n; ++i) c = c + Vec3d{p.x[i], p.y[i], p.z[i]} * (1.0 / p.n);
  struct Flow {
    const char* name;
    double dd;  // D:D per unit rate^2
    Vec3d (*v)(Vec3d);
  };
  const Flow flows[] = {{"extension", 1.5,
                         [](Vec3d r) {
                           return Vec3d{-0.5 * r.x, -0.5 * r.y, r.z};
                         }},
                        {"shear", 2.0,
                         [](Vec3d r) {
                           return Vec3d{r.y, r.x, 0};
                         }},
                        {"rotation", 0.0, [](Vec3d r) {
                           return Vec3d{-r.y, r.x, 0};
                         }}};
  for (const Flow& f : flows) {
    std::vector<Vec3d> v(p.n);
    for (int i = 0; i < p.n; ++i) v[i] = f.v(Vec3d{p.x[i], p.y[i], p.z[i]} - c);
    double mueller = 0, weiler = 0;
    for (int i = 0; i < p.n; ++i)
      for (int j = 0; j < p.n; ++j) {
        const Vec3d x{p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
        const double r2 = dot(x, x);
        if (i == j || r2 >= k.h2) continue;
        const double r = std::sqrt(r2), rr = m / (p.density[i] * p.density[j]);
        mueller += m * kMu * rr * viscosity_laplacian(k, r) * dot(v[i], v[j] - v[i]);
        weiler += m * drop.sp.weiler_scale * kMu * rr * dot(v[i] - v[j], x) / (r2 + 0.01 * k.h2) *
                  spiky_grad_factor(k, r) * dot(v[i], x);
      }
    const double newtonian = -2 * kMu * f.dd * volume;
    const double scale = -2 * kMu * 2.0 * volume;  // the shear's, for rotation
    std::printf("[ viscous  ] %s: Mueller %.3f, Weiler %.3f of -2 mu D:D V%s\n", f.name,
                mueller / (f.dd > 0 ? newtonian : scale), weiler / (f.dd > 0 ? newtonian : scale),
                f.dd > 0 ? "" : " (rotation: of the shear's)");
    if (f.dd == 2) {
      EXPECT_NEAR(weiler / newtonian, 1.0, 0.1);  // the shear its lattice scale is fitted to
    } else if (f.dd == 0) {
      EXPECT_LT(std::fabs(weiler / scale), 1e-12);  // central pair forces: rotation is free
    }
  }
}

// The amplitude of the l = 2 mode after 1.5 / rate over its start, at h = 2 and 3 spacings (16
// across, explicit viscosity). Measured: at h = 2 the drop falls from 0.157 to 0.118 by 1 / rate,
// 0.114 by 1.5 / rate and then stays (a yield: the lattice stiffness above); at h = 3 it rounds
// (0.030 and 0.019 with the calibrated gamma, laplace_factor(3); 0.026 and 0.021 with the
// flat-face gamma alone, Laplace pressure 3.3 x 2 sigma / R: docs/physics.md).
TEST(SurfaceTensionAkinci2013, TheLatticeHoldsTheDropAtTwoSpacingsNotAtThree) {
  if (!slow_tests()) GTEST_SKIP() << "slow: GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  const std::vector<Vec3d> x = prolate_drop(16, 0.15);
  const double rate = 20.0 / 19.0 * kSigma / (kMu * equivalent_radius(x.size()));
  for (const double support : {2.0, 3.0}) {
    Drop drop(x, SurfaceTensionModel::kAkinci2013, support);
    const double start = drop.l2_amplitude();
    drop.run(static_cast<int>(1.0 / rate / kDt));
    const double at1 = drop.l2_amplitude();
    drop.run(static_cast<int>(0.5 / rate / kDt));
    const double at15 = drop.l2_amplitude();
    std::printf(
        "[ stall    ] h = %.0f spacings: amplitude %.4f, after 1 / rate %.4f, 1.5 / rate %.4f\n",
        support, start, at1, at15);
    if (support == 2) {
      EXPECT_GT(at15, 0.6 * start);
    } else {
      EXPECT_LT(at15, 0.3 * start);
    }
  }
}

}  // namespace
}  // namespace gs

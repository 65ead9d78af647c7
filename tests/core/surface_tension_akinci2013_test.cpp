// Akinci 2013 surface tension (core/surface_tension_akinci2013.h) on a free drop: no gravity, heat
// or tools, constant viscosity (physics.viscosity.constant), the explicit viscous force, the
// defaults' offset surface detection. Linear theory: a slightly prolate drop's l = 2 shape mode
// decays at (20/19) sigma / (mu R) in the Stokes regime (the drop-in-vacuum limit of Rallison
// 1980's 40 (lambda + 1) / ((2 lambda + 3)(19 lambda + 16)) sigma / (mu_out R); Lamb 1932 sec.
// 355). Measured here (docs/physics.md): the drop relaxes at 0.24 of that rate at 16 and 24 across
// (c = 3 m/s; the factor depends on c): what the linear rate needs is a follow-up.
#include "core/surface_tension_akinci2013.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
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

SimulationSetup drop_setup(SurfaceTensionModel model) {
  SimulationSetup s;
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
  Drop(const std::vector<Vec3d>& x, SurfaceTensionModel model)
      : setup(drop_setup(model)),
        sp(make_step_params<double>(setup, rest_density(setup))),
        cloud(x, {-0.03, -0.03, -0.03}, {0.03, 0.03, 0.03}, support_radius(setup)) {
    const ParticleView<double> p = cloud.view();
    for (int i = 0; i < p.n; ++i) p.temperature[i] = 1500;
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

double equivalent_radius(std::size_t n) {
  return std::cbrt(3.0 * static_cast<double>(n) / (4 * kPi)) * kSpacing;
}

// The measured l = 2 decay rate over (20/19) sigma / (mu R) of a drop d spacings across cut as a
// spheroid of eps = 0.15 from the lattice (an undeformed lattice: a stretched one springs back
// faster than any surface tension), by least squares of ln(amplitude) over [0.3, 0.6] / rate,
// after the start-up (the surface layer settles within ~0.1 / rate).
double relative_decay_rate(int d, SurfaceTensionModel model) {
  const std::vector<Vec3d> x = prolate_drop(d, 0.15);
  const double R = equivalent_radius(x.size());
  const double rate = 20.0 / 19.0 * kSigma / (kMu * R);
  Drop drop(x, model);
  const int every = 100;
  const int start = static_cast<int>(0.3 / rate / kDt) / every * every;
  const int end = static_cast<int>(0.6 / rate / kDt) / every * every;
  drop.run(start);
  double st = 0, sy = 0, stt = 0, sty = 0;
  int k = 0;
  for (int n = start; n <= end; n += every) {
    const double t = n * kDt, y = std::log(drop.l2_amplitude());
    st += t, sy += y, stt += t * t, sty += t * y, ++k;
    drop.run(every);
  }
  const double slope = (k * sty - st * sy) / (k * stt - st * st);
  std::printf(
      "[ drop     ] %s, %d across (R = %.2f mm, Oh = %.1f): l = 2 decay %.3f /s, "
      "(20/19) sigma / (mu R) = %.3f /s, ratio %.3f\n",
      model == SurfaceTensionModel::kAkinci2013 ? "akinci2013" : "morris2000", d, R * 1e3,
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

}  // namespace
}  // namespace gs

#include "core/pressure_wcsph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/density_sph.h"
#include "core/initial_state.h"
#include "core/viscosity_muller2003.h"
#include "test_cloud.h"
#include "test_terms.h"

namespace gs {
namespace {

// A jittered 10^3 lattice (spacing 1 mm, h = 2 mm) with random velocities and viscosities, its
// density and pressure computed: a closed set of particles with no gravity and no walls involved.
struct Jittered {
  SimulationSetup setup;
  StepParams<double> sp;
  test::TestCloud<double> cloud;

  static std::vector<Vec3d> lattice() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.2e-3, 0.2e-3);
    std::vector<Vec3d> pos;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        for (int k = 0; k < 10; ++k)
          pos.push_back(
              {0.01 + i * 1e-3 + u(rng), 0.01 + j * 1e-3 + u(rng), 0.01 + k * 1e-3 + u(rng)});
    return pos;
  }

  Jittered()
      : sp(make_step_params<double>(setup, rest_density(setup))),
        cloud(lattice(), {0, 0, 0}, {0.04, 0.04, 0.04}, 2e-3) {
    const ParticleView<double> p = cloud.view();
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> v(-0.01, 0.01), mu(1.0, 25.0);
    for (int i = 0; i < p.n; ++i) {
      p.vx[i] = v(rng);
      p.vy[i] = v(rng);
      p.vz[i] = v(rng);
      p.viscosity[i] = mu(rng);
    }
    for (int i = 0; i < p.n; ++i) {
      p.density[i] = density_sph(cloud.neighbors(), p, sp, i);
      p.pressure[i] = PressureWcsph::pressure(sp.glass_forces, sp, p.density[i]);
    }
  }
};

// Total momentum change sum_i m a_i against the scale sum_i m |a_i|.
template <typename Accel>
void expect_momentum_conserved(const Accel& accel, int n) {
  Vec3d total, scale;
  for (int i = 0; i < n; ++i) {
    const Vec3d a = accel(i);
    total += a;
    scale += Vec3d{std::abs(a.x), std::abs(a.y), std::abs(a.z)};
  }
  EXPECT_GT(scale.x, 0.0);
  EXPECT_LT(std::abs(total.x), 1e-12 * scale.x);
  EXPECT_LT(std::abs(total.y), 1e-12 * scale.y);
  EXPECT_LT(std::abs(total.z), 1e-12 * scale.z);
}

TEST(PressureWcsph, RestLatticeInteriorHasZeroPressure) {
  Jittered j;
  const SimulationSetup& s = j.setup;
  const double rho0 = rest_density(s);
  EXPECT_NEAR(rho0, s.material.density, 0.02 * s.material.density);
  EXPECT_DOUBLE_EQ(PressureWcsph::pressure(j.sp.glass_forces, j.sp, rho0), 0.0);
}

// physics.pressure.tensile: false keeps compression, drops tension (p >= 0); the default keeps
// both.
TEST(PressureWcsph, NonTensilePressureIsNeverNegative) {
  SimulationSetup s;
  const double rho0 = rest_density(s), k = s.physics.speed_of_sound * s.physics.speed_of_sound;
  StepParams<double> sp = make_step_params<double>(s, rho0);
  EXPECT_DOUBLE_EQ(PressureWcsph::pressure(sp.glass_forces, sp, 0.99 * rho0),
                   k * (0.99 * rho0 - rho0));
  s.physics.pressure_tensile = false;
  sp = make_step_params<double>(s, rho0);
  EXPECT_EQ(PressureWcsph::pressure(sp.glass_forces, sp, 0.99 * rho0), 0.0);
  EXPECT_DOUBLE_EQ(PressureWcsph::pressure(sp.glass_forces, sp, 1.01 * rho0),
                   k * (1.01 * rho0 - rho0));
}

TEST(PressureWcsph, ForceConservesMomentum) {
  Jittered j;
  const ParticleView<double> p = j.cloud.view();
  expect_momentum_conserved(
      [&](int i) {
        return test::pair_term_acceleration<PressureWcsph>(j.cloud.neighbors(), p, j.sp, i);
      },
      p.n);
}

// The thesis weights viscosity by mu_j alone; the mean (mu_i + mu_j) / 2 keeps it conservative.
TEST(ViscosityMuller2003, ForceConservesMomentumWithNonUniformViscosity) {
  Jittered j;
  const ParticleView<double> p = j.cloud.view();
  expect_momentum_conserved(
      [&](int i) {
        return test::pair_term_acceleration<ViscosityMuller2003>(j.cloud.neighbors(), p, j.sp, i);
      },
      p.n);
}

TEST(PressureWcsph, CompressedPairRepels) {
  SimulationSetup s;
  const StepParams<double> sp = make_step_params<double>(s, rest_density(s));
  test::TestCloud<double> cloud({{0.01, 0.01, 0.01}, {0.0105, 0.01, 0.01}}, {0, 0, 0},
                                {0.02, 0.02, 0.02}, 2e-3);
  const ParticleView<double> p = cloud.view();
  for (int i = 0; i < 2; ++i) {
    p.density[i] = 1.1 * sp.rho0;
    p.pressure[i] = PressureWcsph::pressure(sp.glass_forces, sp, p.density[i]);
  }
  const int left = p.id[0] == 0 ? 0 : 1;
  EXPECT_LT(test::pair_term_acceleration<PressureWcsph>(cloud.neighbors(), p, sp, left).x, 0.0);
  EXPECT_GT(test::pair_term_acceleration<PressureWcsph>(cloud.neighbors(), p, sp, 1 - left).x, 0.0);
}

}  // namespace
}  // namespace gs

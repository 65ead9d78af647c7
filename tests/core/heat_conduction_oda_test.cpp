#include "core/heat_conduction_oda.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/density_sph.h"
#include "core/initial_state.h"
#include "test_cloud.h"
#include "test_terms.h"

namespace gs {
namespace {

std::vector<Vec3d> lattice(int n, double s, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Vec3d> pos;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        pos.push_back({0.01 + i * s + u(rng), 0.01 + j * s + u(rng), 0.01 + k * s + u(rng)});
  return pos;
}

// sum_i m c dT_i = 0: conduction only moves heat between particles.
TEST(HeatConductionOda, ConservesTotalHeat) {
  for (HeatModel model : {HeatModel::kSi, HeatModel::kThesisPerStep}) {
    SimulationSetup s;
    s.physics.heat_model = model;
    const StepParams<double> sp = make_step_params<double>(s, rest_density(s));
    test::TestCloud<double> cloud(lattice(10, 1e-3, 0.2e-3, 3), {0, 0, 0}, {0.04, 0.04, 0.04},
                                  2e-3);
    const ParticleView<double> p = cloud.view();
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> t(40.0, 1500.0);
    for (int i = 0; i < p.n; ++i) p.temperature[i] = t(rng);
    double total = 0, scale = 0;
    for (int i = 0; i < p.n; ++i) {
      const double dt = test::conduction_change(cloud.neighbors(), p, sp, i);
      total += dt;
      scale += std::abs(dt);
    }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(std::abs(total), 1e-12 * scale);
  }
}

// kSi approximates dT/dt = D lap T: for T = x^2 + 2 y^2 (lap T = 6 K/m^2) an interior particle of
// the lattice heats at 6 D within the lattice-sum error of the (h^2/22) factor.
TEST(HeatConductionOda, SiRateApproximatesDiffusion) {
  SimulationSetup s;
  s.physics.smoothing_length_ratio = 3.0;
  const StepParams<double> sp = make_step_params<double>(s, rest_density(s));
  test::TestCloud<double> cloud(lattice(11, 1e-3, 0, 0), {0, 0, 0}, {0.04, 0.04, 0.04}, 3e-3);
  const ParticleView<double> p = cloud.view();
  for (int i = 0; i < p.n; ++i) {
    const double x = p.x[i] - 0.015, y = p.y[i] - 0.015;
    p.temperature[i] = 1000 + 1e6 * (x * x + 2 * y * y);
  }
  const double diffusivity =
      s.material.conductivity / (s.material.density * s.material.heat_capacity);
  int checked = 0;
  for (int i = 0; i < p.n; ++i) {
    if (std::abs(p.x[i] - 0.015) > 1e-4 || std::abs(p.y[i] - 0.015) > 1e-4 ||
        std::abs(p.z[i] - 0.015) > 1e-4)
      continue;
    const double rate = test::conduction_change(cloud.neighbors(), p, sp, i) / s.solver.dt;
    EXPECT_NEAR(rate, 6e6 * diffusivity, 0.03 * 6e6 * diffusivity);
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

}  // namespace
}  // namespace gs

// Surface detection by the neighbourhood offset and the exposed areas (core/surface_particles.h),
// measured through the heat they lose: one step of air cooling alone (no conduction at a uniform
// temperature) takes dT_i = alpha A_i / s^2 (T_r - T) from each surface particle, so the summed
// exposed area is sum_i dT_i / (alpha (T_r - T)) s^2.
#include "core/surface_particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/initial_state.h"
#include "core/step.h"
#include "core/step_params.h"
#include "tests/core/test_cloud.h"

namespace gs {
namespace {

constexpr double kPi = 3.14159265358979323846;

SimulationSetup cooling_only(double spacing) {
  SimulationSetup s;
  s.body.spacing = spacing;
  s.physics.gravity = s.physics.viscosity = s.physics.tweezers = false;
  s.physics.surface_tension = false;
  s.physics.surface_detection = SurfaceDetection::kOffset;
  s.physics.heat_model = HeatModel::kSi;
  s.physics.air_temperature = 0;
  s.physics.domain_min = {-0.05, -0.05, -0.05};
  return s;
}

struct Exposure {
  double area = 0;  // [m^2] summed exposed area
  int surface = 0;  // surface particles
};

// One step of the cloud at `positions` (all at 1000 degC), air cooling only.
Exposure exposure(const std::vector<Vec3d>& positions, double s) {
  const SimulationSetup setup = cooling_only(s);
  StepParams<double> sp = make_step_params<double>(setup, rest_density(setup));
  sp.conduction[0].conduction = 0;
  test::TestCloud<double> cloud(positions, {-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05},
                                support_radius(setup));
  const ParticleView<double> p = cloud.view();
  for (int i = 0; i < p.n; ++i) p.temperature[i] = 1000;
  step(cloud.exec(), cloud.buffers(), sp);
  const ParticleView<double> q = cloud.view();
  const double alpha = sp.surface_heat[0].air_cooling;
  Exposure e;
  for (int i = 0; i < q.n; ++i) {
    e.area += (q.temperature[i] - 1000) / (alpha * (0 - 1000)) * s * s;
    e.surface += (q.flags[i] & flag::kSurface) ? 1 : 0;
  }
  return e;
}

std::vector<Vec3d> cube(int n, double s) {
  std::vector<Vec3d> x;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        x.push_back({(i - 0.5 * (n - 1)) * s, (j - 0.5 * (n - 1)) * s, (k - 0.5 * (n - 1)) * s});
  return x;
}

// Lattice sites within d/2 spacings of the centre of a d^3 block: a sphere d spacings across.
std::vector<Vec3d> sphere(int d, double s) {
  std::vector<Vec3d> x;
  for (const Vec3d& c : cube(d, s))
    if (c.x * c.x + c.y * c.y + c.z * c.z < 0.25 * d * d * s * s) x.push_back(c);
  return x;
}

// A 16^3 cube: 6 L^2, L = 16 s. Counting s^2 per surface particle (the thesis) gives 1352 s^2,
// 12 % short, because edges and corners count once. The exposed areas give 0.928 x 6 L^2: edge
// offsets are 1.19 and corner offsets 1.21 of a face's (the kernel sees their missing
// neighbourhoods overlap), so an edge counts 1.42 s^2 and a corner 1.46 s^2. The surface the
// kernel resolves is the cube rounded by half a spacing (Steiner: 0.973 x 6 L^2).
TEST(SurfaceParticles, ACubesExposedAreaIsWithinEightPercentOfSixLSquared) {
  const double s = 1e-3, L = 16 * s;
  const Exposure e = exposure(cube(16, s), s);
  std::printf("[ area     ] cube 16^3: %d surface particles, area %.4f of 6 L^2\n", e.surface,
              e.area / (6 * L * L));
  EXPECT_EQ(e.surface, 16 * 16 * 16 - 14 * 14 * 14);  // the outer layer, nothing inside it
  EXPECT_NEAR(e.area / (6 * L * L), 1.0, 0.08);
  EXPECT_GT(e.area / (6 * L * L), 0.92);  // better than one s^2 each (0.880)
}

// Lattice spheres 16 and 24 spacings across against 4 pi R^2 with R of the same volume,
// (3 N / (4 pi))^(1/3) s: measured -4.3 % and -2.6 %.
TEST(SurfaceParticles, ASpheresExposedAreaIsWithinFivePercentOfFourPiRSquared) {
  const double s = 1e-3;
  for (int d : {16, 24}) {
    const std::vector<Vec3d> x = sphere(d, s);
    const double R = std::cbrt(3.0 * static_cast<double>(x.size()) / (4 * kPi)) * s;
    const Exposure e = exposure(x, s);
    const double ratio = e.area / (4 * kPi * R * R);
    std::printf("[ area     ] sphere %d across: %d surface particles, area %.4f of 4 pi R^2\n", d,
                e.surface, ratio);
    EXPECT_NEAR(ratio, 1.0, 0.05) << d;
  }
}

// The offset depends on positions only: a cube whose outer layer is pulled in by 15 % of a spacing
// (of the order of what the tensile pressure does to it, which brings it to rho0, where the density
// flag loses it) keeps every outer particle a surface particle and no inner one.
TEST(SurfaceParticles, ACompressedOuterLayerStaysTheSurface) {
  const double s = 1e-3, half = 7.5 * s;
  std::vector<Vec3d> x = cube(16, s);
  for (Vec3d& c : x)
    for (double* a : {&c.x, &c.y, &c.z})
      if (std::abs(*a) > half - 0.01 * s) *a -= 0.15 * s * (*a > 0 ? 1 : -1);
  const Exposure e = exposure(x, s);
  EXPECT_EQ(e.surface, 16 * 16 * 16 - 14 * 14 * 14);
  // (Its exposed area grows with the compression, to 1.53 x 6 L^2 here: docs/physics.md.)
}

}  // namespace
}  // namespace gs

// Splatting (render/splat_volume.h, render/volume_builder.h): the density volume (2.34) integrates
// to the particles' total, glass at rest reads 1, temperatures average, results don't depend on
// threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/synthetic_body.h"
#include "render/volume_builder.h"
#include "render_test_scene.h"

namespace gs::render {
namespace {

using testing::necked_body;

double voxel_volume(const VolumeGrid& g) {
  return double(g.voxel) * g.voxel * g.voxel;
}

TEST(SplatVolume, RawDensityIntegratesToCountTimesKernelIntegral) {
  const SyntheticBody body = lattice_body(8, 1e-3, {0, 0, 0.02}, 1000, 1000);
  Volume v;
  build_volume(body.view(), 128, v);
  double sum = 0;
  for (float d : v.density_sum) sum += d;
  const double expected = 8 * 8 * 8 * density_kernel_volume(body.support_radius);
  EXPECT_NEAR(sum * voxel_volume(v.grid) / expected, 1.0, 2e-3);
}

TEST(SplatVolume, NormalisedDensityIntegratesToBodyVolume) {
  const SyntheticBody body = necked_body(1e-3, {0, 0, 0.01}, 4e-3, 16e-3, 0.4, 1400, 900);
  Volume v;
  build_volume(body.view(), 96, v);
  double sum = 0;
  for (std::size_t i = 0; i < v.texels.size(); i += 2) sum += v.texels[i];
  const double body_volume = body.temperature.size() * std::pow(body.spacing, 3);
  EXPECT_NEAR(sum * voxel_volume(v.grid) / body_volume, 1.0, 5e-3);
}

TEST(SplatVolume, GlassAtRestReadsOneInsideAndHalfAtTheSurface) {
  const SyntheticBody body = lattice_body(16, 1e-3, {0, 0, 0}, 1000, 1000);
  Volume v;
  build_volume(body.view(), 128, v);
  const VolumeGrid& g = v.grid;
  // Voxel nearest to the body's centre, then along +x to where the continuum body ends (8 mm).
  auto density_at_x = [&](double x) {
    const int i = int(std::floor((x - g.origin[0]) / g.voxel));
    const int j = g.ny / 2, k = g.nz / 2;
    EXPECT_LT(i, g.nx);
    return v.texels[2 * ((std::size_t(k) * g.ny + j) * g.nx + i)];
  };
  EXPECT_NEAR(density_at_x(0.0), 1.0, 0.01);
  EXPECT_NEAR(density_at_x(8e-3), 0.5, 0.08);
  EXPECT_LT(density_at_x(9.45e-3), 0.01);  // one h beyond the outermost particle: nearly 0
}

TEST(SplatVolume, TemperatureIsTheWeightedAverage) {
  SyntheticBody uniform = lattice_body(6, 1e-3, {0, 0, 0}, 1234, 1234);
  Volume v;
  build_volume(uniform.view(), 64, v);
  int reached = 0;
  for (std::size_t i = 0; i < v.texels.size(); i += 2) {
    if (v.texels[i] <= 0) continue;
    ++reached;
    ASSERT_NEAR(v.texels[i + 1], 1234.0f, 1e-3f);
  }
  EXPECT_GT(reached, 1000);
  // A linear gradient is reproduced in the interior, to within 3% of one layer's step (the discrete
  // weights are symmetric only on and midway between layers).
  const SyntheticBody ramp = lattice_body(12, 1e-3, {0, 0, 0}, 800, 1500);
  build_volume(ramp.view(), 64, v);
  const VolumeGrid& g = v.grid;
  const int i = g.nx / 2, j = g.ny / 2;
  for (int k = g.nz / 3; k < 2 * g.nz / 3; ++k) {
    const double z = g.origin[2] + (k + 0.5) * g.voxel;
    const double expected = 800 + (z + 5.5e-3) / 11e-3 * 700;
    EXPECT_NEAR(v.texels[2 * ((std::size_t(k) * g.ny + j) * g.nx + i) + 1], expected,
                0.03 * 700 / 11)
        << k;
  }
}

TEST(SplatVolume, GridFitsBoundsPlusOneSupportRadiusWithCubicVoxels) {
  const SyntheticBody body = necked_body(1e-3, {0.01, 0, 0.005}, 3e-3, 20e-3, 0.5, 1200, 900);
  const ParticlesView view = body.view();
  const VolumeGrid g = fit_volume_grid(view, 128);
  EXPECT_EQ(g.nz, 128);  // the column's height is its longest side
  EXPECT_NEAR(g.voxel, (20e-3 + 2 * body.support_radius) / 128, 1e-9);
  const float h = float(body.support_radius);
  for (int a = 0; a < 3; ++a) {
    float lo = view.position[a], hi = lo;
    for (int p = 0; p < view.count; ++p) {
      lo = std::min(lo, view.position[3 * p + a]);
      hi = std::max(hi, view.position[3 * p + a]);
    }
    const int n = a == 0 ? g.nx : a == 1 ? g.ny : g.nz;
    EXPECT_LE(g.origin[a], lo - h + 1e-7f) << a;
    EXPECT_GE(g.origin[a] + n * g.voxel, hi + h - 1e-7f) << a;
    EXPECT_LT(n * g.voxel, hi - lo + 2 * h + g.voxel + 1e-7f) << a;  // no more than one extra voxel
  }
}

TEST(SplatVolume, SameSumsForAnyThreadCount) {
  const SyntheticBody body = necked_body(1e-3, {0, 0, 0}, 4e-3, 14e-3, 0.4, 1400, 900);
  Volume one, many;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  build_volume(body.view(), 64, one);
  omp_set_num_threads(std::max(2, threads));
  build_volume(body.view(), 64, many);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.texels, many.texels);
}

TEST(SplatVolume, RejectsNonFinitePositionNamingTheParticle) {
  SyntheticBody body = lattice_body(3, 1e-3, {0, 0, 0}, 1000, 1000);
  body.position[3 * 5 + 1] = std::nanf("");
  Volume v;
  try {
    build_volume(body.view(), 32, v);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(), "render: particle 5 has a non-finite position");
  }
}

TEST(SplatVolume, KernelsMatchTheirEquations) {
  // q = r^2 / h^2
  EXPECT_FLOAT_EQ(density_weight_2_34(0.0f), 1.0f);
  EXPECT_FLOAT_EQ(density_weight_2_34(0.25f), 0.5625f);      // (1 - 1/4)^2
  EXPECT_FLOAT_EQ(temperature_weight_2_37(0.25f), 0.9375f);  // 1 - (1/4)^2
  EXPECT_EQ(density_weight_2_34(1.0f), 0.0f);
  EXPECT_EQ(temperature_weight_2_37(1.25f), 0.0f);
}

}  // namespace
}  // namespace gs::render

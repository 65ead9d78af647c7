// Surface tension of Morris 2000 (core/surface_tension_morris2000.h) against the continuum: on a
// lattice whose colour field is set to C = C0 + g (x - xc) + beta |r - rc|^2, the sums of a
// particle at rc approximate grad C = g x and lap C = 6 beta, so a surface particle there
// accelerates by f / rho = -sigma lap C grad C / (|grad C| rho) = -6 sigma beta / rho along x.
#include "core/surface_tension_morris2000.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/force_pass.h"
#include "core/initial_state.h"
#include "core/step_params.h"
#include "test_cloud.h"
#include "test_terms.h"

namespace gs {
namespace {

constexpr double kG = 1e3;     // [1/m] gradient of C along x
constexpr double kBeta = 1e5;  // [1/m^2] curvature of C: lap C = 6 beta

// An 11^3 lattice of the default spacing, h = 4 spacings, at rest density with the colour field
// above, and the index of its centre particle (a surface particle: its own density is set below
// the threshold).
struct ColouredLattice {
  SimulationSetup setup;
  StepParams<double> sp;
  test::TestCloud<double> cloud;
  int centre = -1;
  double rho_centre = 0;

  static std::vector<Vec3d> lattice(double s) {
    std::vector<Vec3d> pos;
    for (int i = 0; i < 11; ++i)
      for (int j = 0; j < 11; ++j)
        for (int k = 0; k < 11; ++k) pos.push_back({0.01 + i * s, 0.01 + j * s, 0.01 + k * s});
    return pos;
  }

  explicit ColouredLattice(bool on)
      : setup(with_surface_tension(on)),
        sp(make_step_params<double>(setup, rest_density(setup))),
        cloud(lattice(setup.body.spacing), {0, 0, 0}, {0.04, 0.04, 0.04}, support_radius(setup),
              512) {
    const ParticleView<double> p = cloud.view();
    const double c = 0.01 + 5 * setup.body.spacing;
    for (int i = 0; i < p.n; ++i) {
      const double x = p.x[i] - c, y = p.y[i] - c, z = p.z[i] - c;
      p.density[i] = sp.rho0;
      p.color[i] = 0.5 + kG * x + kBeta * (x * x + y * y + z * z);
      if (x * x + y * y + z * z < 1e-12) centre = i;
    }
    rho_centre = 0.9 * sp.rho0;  // below surface_density_ratio (0.98) rho0
    p.density[centre] = rho_centre;
  }
  static SimulationSetup with_surface_tension(bool on) {
    SimulationSetup s;
    s.physics.surface_tension = on;
    s.physics.surface_tension_model = SurfaceTensionModel::kMorris2000;
    s.physics.smoothing_length_ratio = 4;
    return s;
  }
};

TEST(SurfaceTensionMorris2000, AccelerationMatchesTheContinuumOnAQuadraticColourField) {
  const ColouredLattice l(true);
  const ParticleView<double> p = l.cloud.view();
  const Vec3d a = test::pair_term_acceleration<SurfaceTensionMorris2000>(l.cloud.neighbors(), p,
                                                                         l.sp, l.centre);
  const double expected = -6 * l.setup.material.surface_tension * kBeta / l.rho_centre;
  // The lattice sums of grad and lap W_poly6 at h = 4 spacings are within 0.6 % and 2 % of the
  // integrals (at the default h = 2 spacings the Laplacian's sum is 0.67 of it, the gradient's
  // 1.05: the CSF curvature of a coarse lattice is 36 % low).
  EXPECT_NEAR(a.x, expected, 0.03 * std::abs(expected));
  EXPECT_LT(std::abs(a.y), 1e-9 * std::abs(expected));  // the lattice is symmetric in y and z
  EXPECT_LT(std::abs(a.z), 1e-9 * std::abs(expected));
}

// Registered in GlassForces: the glass acceleration of the surface particle gains exactly this
// term when surface tension is on, and nothing while it is off or the particle is inside.
TEST(SurfaceTensionMorris2000, ActsThroughTheForceListOnSurfaceParticlesOnly) {
  const ColouredLattice on(true), off(false);
  auto glass = [](const ColouredLattice& l, int i) {
    const ParticleView<double> p = l.cloud.view();
    return glass_acceleration(p, l.sp, i, [&](unsigned acting) {
      return glass_sums(p, l.cloud.neighbors(), l.sp, acting, i);
    });
  };
  const Vec3d term = test::pair_term_acceleration<SurfaceTensionMorris2000>(
      on.cloud.neighbors(), on.cloud.view(), on.sp, on.centre);
  const Vec3d diff = glass(on, on.centre) - glass(off, off.centre);
  EXPECT_NEAR(diff.x, term.x, 1e-9 * std::abs(term.x));
  EXPECT_GT(std::abs(term.x), 0.0);
  const int inside = on.centre + 1;  // at rest density: not a surface particle
  const Vec3d same = glass(on, inside) - glass(off, inside);
  EXPECT_EQ(same.x, 0.0);
  EXPECT_EQ(same.y, 0.0);
  EXPECT_EQ(same.z, 0.0);
}

}  // namespace
}  // namespace gs

// Bodies of any shape (core/body_shapes.h) and several bodies in one setup (core/initial_state.h):
// particle counts against the analytic volume, the cube's lattice unchanged, each body's
// temperature and material in its particles, and the checks of check_setup.
#include "core/body_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backends/backends.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "core/particle_state.h"

namespace gs {
namespace {

constexpr double kS = 1.0e-3;  // [m] spacing

BodySpec shaped(BodyShape shape) {
  BodySpec b;
  b.shape = shape;
  b.spacing = kS;
  b.center = {0, 0, 0.03};
  b.holder.kind = HolderKind::kNone;
  return b;
}

// The particles per body against V / s^3: a lattice point stands for a cube of s^3, so the count
// differs from the volume only by the lattice's staircase at the surface. The tolerances are the
// measured differences at these sizes (8 to 16 spacings across) rounded up.
struct ShapeCase {
  const char* name;
  BodySpec body;
  double tolerance;  // [-] relative
};

std::vector<ShapeCase> shape_cases() {
  std::vector<ShapeCase> c;
  BodySpec box = shaped(BodyShape::kBox);
  box.size = {12e-3, 8e-3, 5e-3};
  c.push_back({"box", box, 0.0});
  BodySpec sphere = shaped(BodyShape::kSphere);
  sphere.radius = 8e-3;
  c.push_back({"sphere", sphere, 0.02});
  BodySpec ellipsoid = shaped(BodyShape::kEllipsoid);
  ellipsoid.radii = {8e-3, 6e-3, 5e-3};
  c.push_back({"ellipsoid", ellipsoid, 0.03});
  BodySpec rod = shaped(BodyShape::kRod);
  rod.radius = 4e-3;
  rod.length = 20e-3;
  c.push_back({"rod along z", rod, 0.03});
  rod.axis = {1, 1, 1};
  c.push_back({"rod along (1, 1, 1)", rod, 0.04});
  BodySpec tube = shaped(BodyShape::kTube);
  tube.radius = 6e-3;
  tube.wall = 2e-3;
  tube.length = 16e-3;
  tube.axis = {0, 1, 0};
  c.push_back({"tube along y", tube, 0.05});
  return c;
}

TEST(BodyShapes, ParticleCountIsTheVolumeOverSpacingCubed) {
  for (const ShapeCase& c : shape_cases()) {
    const double expected = body_volume(c.body) / (kS * kS * kS);
    const double n = static_cast<double>(body_particle_count(c.body));
    EXPECT_LE(std::abs(n - expected), c.tolerance * expected + 1e-9)
        << c.name << ": " << n << " particles, V / s^3 = " << expected;
    EXPECT_TRUE(body_dimension_problem(c.body).key.empty()) << c.name;
  }
}

TEST(BodyShapes, EveryParticleIsInsideItsShape) {
  for (const ShapeCase& c : shape_cases()) {
    const Vec3d a = c.body.shape == BodyShape::kTube || c.body.shape == BodyShape::kRod
                        ? unit_axis(c.body)
                        : Vec3d{0, 0, 1};
    for_each_body_point(c.body, [&](const Vec3d& d, const std::array<int, 3>&) {
      const double t = dot(d, a), r = length(d - a * t);
      switch (c.body.shape) {
        case BodyShape::kSphere:
          EXPECT_LE(length(d), c.body.radius * (1 + 1e-9)) << c.name;
          break;
        case BodyShape::kTube:
          EXPECT_GE(r, (c.body.radius - c.body.wall) * (1 - 1e-9)) << c.name;
          [[fallthrough]];
        case BodyShape::kRod:
          EXPECT_LE(r, c.body.radius * (1 + 1e-9)) << c.name;
          EXPECT_LE(std::abs(t), 0.5 * c.body.length * (1 + 1e-9)) << c.name;
          break;
        default:
          break;
      }
    });
  }
}

// The cube of particles_per_side keeps its lattice: centre + (i - (n - 1) / 2) s, x fastest, and
// the rod holder fixes the same particles as before shapes existed.
TEST(BodyShapes, TheCubeIsTheLatticeItAlwaysWas) {
  SimulationSetup s;
  const BodySpec& b = s.body;
  const int n = b.particles_per_side;
  ASSERT_EQ(b.shape, BodyShape::kCube);
  ASSERT_EQ(particle_count(s), n * n * n);
  HostParticles<double> host(n * n * n, ParticleFields{}, false);
  fill_initial_state(s, host.view());
  const ParticleView<double> p = host.view();
  const double c = 0.5 * (n - 1);
  int k = 0;
  for (int iz = 0; iz < n; ++iz)
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix, ++k) {
        ASSERT_EQ(p.x[k], b.center.x + (ix - c) * b.spacing);
        ASSERT_EQ(p.y[k], b.center.y + (iy - c) * b.spacing);
        ASSERT_EQ(p.z[k], b.center.z + (iz - c) * b.spacing);
        const double dx = (ix - c) * b.spacing, dy = (iy - c) * b.spacing;
        const bool held = dx * dx + dy * dy <= b.holder.radius * b.holder.radius &&
                          iz * b.spacing <= b.holder.height;
        ASSERT_EQ((p.flags[k] & flag::kFixed) != 0, held) << k;
        ASSERT_EQ(material_of(p.flags[k]), 0);
      }
}

// Two rods joined end to end (one spacing apart, the same lattice) at their own temperatures and
// of two glasses: each body's particles follow in id order with its temperature and material.
SimulationSetup two_rods() {
  SimulationSetup s;
  s.body = shaped(BodyShape::kRod);
  s.body.radius = 3e-3;
  s.body.length = 10e-3;
  s.body.center = {0, 0, 0.01};
  s.body.temperature = 1000;
  s.body.holder = {HolderKind::kBottomLayer, 2, 0, 0};
  MoreBody top;
  top.body = s.body;
  top.body.center = {0, 0, 0.02};
  top.body.temperature = 1300;
  top.body.holder.kind = HolderKind::kNone;
  top.material.name = "stiffer";
  top.material.vft_a = -2.5;
  top.material.heat_capacity = 900;
  s.more_bodies.push_back(top);
  s.physics.heat = false;
  s.physics.tweezers = false;
  s.physics.viscosity_max = 1e5;
  s.physics.freeze_viscosity = 1e6;
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  s.solver.backend = BackendKind::kCpu;
  s.solver.precision = Precision::kDouble;
  s.solver.threads = 1;
  return s;
}

TEST(SeveralBodies, EachBodyKeepsItsTemperatureMaterialAndHolder) {
  const SimulationSetup s = two_rods();
  const long long n0 = body_particle_count(s.body), n1 = body_particle_count(s.more_bodies[0].body);
  ASSERT_EQ(particle_count(s), n0 + n1);
  ASSERT_EQ(setup_materials(s).size(), 2u);
  std::unique_ptr<Simulation> sim = make_simulation(s);
  sim->step({});
  const Snapshot snap = sim->snapshot();
  const auto& t = snap.find("temperature")->f64;
  const auto& mu = snap.find("viscosity")->f64;
  const auto& f = snap.find("flags")->u32;
  int fixed = 0;
  for (int i = 0; i < snap.count; ++i) {
    const int body = i < n0 ? 0 : 1;
    const MaterialSpec& m = material_at(s, body);
    const double temperature = body_at(s, body).temperature;
    ASSERT_EQ(t[i], temperature) << i;
    ASSERT_EQ(material_of(f[i]), body) << i;
    // (2.17) each particle's viscosity from its own glass's VFT constants.
    const double vft = std::pow(10.0, m.vft_a + m.vft_b / (temperature - m.vft_t0));
    ASSERT_NEAR(mu[i], vft, 1e-9 * vft) << i;
    fixed += (f[i] & flag::kFixed) ? 1 : 0;
  }
  // bottom_layer 2 of the lower rod: its two lowest cross-sections.
  EXPECT_EQ(fixed, 2 * n0 / 10);
}

// Conduction between two bodies of different heat capacity exchanges heat, and conserves it:
// sum_i m c_i T_i stays put (no surface heat terms).
TEST(SeveralBodies, ConductionBetweenGlassesOfDifferentHeatCapacityConservesHeat) {
  SimulationSetup s = two_rods();
  s.physics.heat = true;
  s.physics.air_heat_transfer = 0;
  s.physics.viscosity = false;
  s.physics.gravity = false;
  s.physics.surface_tension = false;
  s.solver.dt = 2e-4;
  const long long n0 = body_particle_count(s.body);
  std::unique_ptr<Simulation> sim = make_simulation(s);
  auto heat = [&](const Snapshot& snap, double& lower) {
    const auto& t = snap.find("temperature")->f64;
    double total = 0;
    lower = 0;
    for (int i = 0; i < snap.count; ++i) {
      total += material_at(s, i < n0 ? 0 : 1).heat_capacity * t[i];
      if (i < n0) lower += t[i] / n0;
    }
    return total;
  };
  double lower0 = 0, lower1 = 0;
  const double before = heat(sim->snapshot(), lower0);
  for (int k = 0; k < 500; ++k) sim->step({});
  const double after = heat(sim->snapshot(), lower1);
  EXPECT_GT(lower1, lower0 + 0.5);  // [degC] the colder rod warmed up at the joint
  EXPECT_NEAR(after, before, 1e-12 * before);
}

SimulationSetup expect_rejected(const SimulationSetup& s, const std::string& part) {
  try {
    check_setup(s);
    ADD_FAILURE() << "accepted; expected an error containing '" << part << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  return s;
}

TEST(SeveralBodies, CheckSetupRejectsOverlapsMismatchesAndBadDimensions) {
  SimulationSetup s = two_rods();
  s.more_bodies[0].body.center.z = 0.0195;  // half a spacing into the lower rod
  expect_rejected(s, "bodies 0 and 1 overlap");
  s = two_rods();
  s.more_bodies[0].body.spacing = 0.5e-3;
  expect_rejected(s, "bodies.1.spacing = 0.0005 m differs from the first body's");
  s = two_rods();
  s.more_bodies[0].material.density = 2500;
  expect_rejected(s, "bodies.1.material.density = 2.5e+03 kg/m^3 differs");
  s = two_rods();
  s.more_bodies[0].body.center.z = 0.099;
  expect_rejected(s, "the body bodies.1 (");
  s = two_rods();
  s.body.radius = 0.5e-3;
  expect_rejected(s, "bodies.0.radius = 0.0005 m is below one spacing");
  s = two_rods();
  s.more_bodies[0].body.axis = {0, 0, 0};
  expect_rejected(s, "bodies.1.axis = [0, 0, 0] has no direction");
  s = two_rods();
  s.more_bodies[0].body.shape = BodyShape::kTube;
  s.more_bodies[0].body.wall = 3e-3;
  expect_rejected(s, "bodies.1.wall = 0.003 m is not thinner than the radius");
  SimulationSetup one;
  one.body = shaped(BodyShape::kSphere);
  one.body.radius = 1e-3;  // the centre and its six neighbours: 7 particles
  expect_rejected(one, "body.spacing: the sphere holds 7 particles");
}

// The overlap check hashes only particles within a spacing of a later body: a scene of one body of
// the largest size (714,516,984 particles, whose hash alone would take ~100 GB and minutes) is
// checked without enumerating it; overlaps are still found.
TEST(SeveralBodies, TheOverlapCheckHashesOnlyParticlesNearALaterBody) {
  SimulationSetup big;
  big.body.particles_per_side = kMaxParticlesPerSide;
  EXPECT_LT(first_body_overlap(big).first, 0);
  SimulationSetup s = two_rods();
  EXPECT_LT(first_body_overlap(s).first, 0);
  s.more_bodies[0].body.center.z = 0.0195;
  EXPECT_EQ(first_body_overlap(s).second, 1);
}

}  // namespace
}  // namespace gs

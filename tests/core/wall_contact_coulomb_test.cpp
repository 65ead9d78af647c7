// The walls' boundary conditions (core/wall_contact_coulomb.h): Coulomb friction against the
// analytic slide and stick on a slope, no slip, energy never gained; in whole runs a block sliding
// down an inclined gravity, a sheet that sticks and a hot cube slumping on a no-slip vs a
// free-slip floor.
#include "core/wall_contact_coulomb.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "backends/backends.h"
#include "core/initial_state.h"
#include "core/integrate_symplectic_euler.h"

namespace gs {
namespace {

constexpr double kG = 9.81;  // [m/s^2]

struct One {
  double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, ax = 0, ay = 0, az = 0;
  std::uint32_t flags = 0;
  ParticleView<double> view() {
    ParticleView<double> p;
    p.n = 1;
    p.x = &x, p.y = &y, p.z = &z, p.vx = &vx, p.vy = &vy, p.vz = &vz;
    p.ax = &ax, p.ay = &ay, p.az = &az, p.flags = &flags;
    return p;
  }
};

// Gravity tilted by theta about y: the floor is a slope of angle theta, down the slope is +x.
SimulationSetup slope(double theta_deg, WallCondition floor, double mu) {
  const double t = theta_deg * std::numbers::pi / 180;
  SimulationSetup s;
  s.physics.gravity_vector = {kG * std::sin(t), 0, -kG * std::cos(t)};
  s.physics.floor = {floor, mu};
  return s;
}

// One particle on the floor under the slope's gravity, `steps` steps of the step's
// integrate-then-walls, starting at rest or at vx0.
One slide(const SimulationSetup& s, int steps, double vx0 = 0) {
  const StepParams<double> sp = make_step_params<double>(s, 2230.0);
  One q;
  q.vx = vx0;
  for (int k = 0; k < steps; ++k) {
    q.ax = s.physics.gravity_vector.x;
    q.az = s.physics.gravity_vector.z;
    integrate_symplectic_euler(q.view(), sp, 0);
    wall_contact_coulomb(q.view(), sp, 0);
  }
  return q;
}

// Sliding (mu < tan theta): the floor takes g cos theta dt of normal velocity each step, friction
// mu g cos theta dt of tangential: v = N dt g (sin - mu cos), exactly but for rounding.
TEST(WallContactCoulomb, SlidingDownASlopeAcceleratesAtGTimesSinMinusMuCos) {
  const double theta = 30 * std::numbers::pi / 180, mu = 0.3;
  const SimulationSetup s = slope(30, WallCondition::kFriction, mu);
  const int n = 1000;
  const One q = slide(s, n);
  const double a = kG * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(q.vx, n * s.solver.dt * a, 1e-9 * n * s.solver.dt * a);
  // x_N = sum_k k dt^2 a: the position follows the final velocity of each step.
  EXPECT_NEAR(q.x, 0.5 * n * (n + 1) * s.solver.dt * s.solver.dt * a, 1e-9 * q.x);
  EXPECT_EQ(q.z, 0.0);
  EXPECT_EQ(q.vz, 0.0);
}

// Sticking (mu >= tan theta): static friction holds the particle where it is.
TEST(WallContactCoulomb, StaysPutOnASlopeWhenMuIsAtLeastTanTheta) {
  const One q = slide(slope(30, WallCondition::kFriction, 0.58), 1000);  // tan 30 deg = 0.577
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.vx, 0.0);
}

// Thrown down a gentle slope (mu > tan theta): decelerates at g (mu cos - sin) and stops for good.
TEST(WallContactCoulomb, ThrownAlongASlopeDeceleratesAtGTimesMuCosMinusSin) {
  const double theta = 20 * std::numbers::pi / 180, mu = 0.8, v0 = 0.05;
  const SimulationSetup s = slope(20, WallCondition::kFriction, mu);
  const double decel = kG * (mu * std::cos(theta) - std::sin(theta));  // 4.02 m/s^2
  const int n = 500;                                                   // 0.01 s, before it stops
  EXPECT_NEAR(slide(s, n, v0).vx, v0 - n * s.solver.dt * decel, 1e-9);
  const One stopped = slide(s, 1000, v0);  // 0.02 s: it stopped at v0 / decel = 0.0124 s
  EXPECT_EQ(stopped.vx, 0.0);
  EXPECT_NEAR(stopped.x, v0 * v0 / (2 * decel), 0.01 * v0 * v0 / (2 * decel));
}

// No slip: a particle that reaches the floor loses its tangential velocity and keeps the
// tangential position it had before the step.
TEST(WallContactCoulomb, NoSlipStopsTheTangentialMotionOnContact) {
  SimulationSetup s;
  ASSERT_EQ(s.physics.floor.condition, WallCondition::kNoSlip);  // the default
  const StepParams<double> sp = make_step_params<double>(s, 2230.0);
  One q;
  q.x = 0.01, q.y = -0.02, q.z = 1e-6;
  q.vx = 0.3, q.vy = -0.2, q.vz = -1;
  integrate_symplectic_euler(q.view(), sp, 0);
  wall_contact_coulomb(q.view(), sp, 0);
  EXPECT_EQ(q.z, 0.0);
  EXPECT_EQ(q.vx, 0.0);
  EXPECT_EQ(q.vy, 0.0);
  EXPECT_EQ(q.vz, 0.0);
  EXPECT_NEAR(q.x, 0.01, 1e-18);
  EXPECT_NEAR(q.y, -0.02, 1e-18);
}

// No condition gains kinetic energy at any wall, corners included, for any restitution <= 1.
TEST(WallContactCoulomb, NoWallGainsKineticEnergy) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (WallCondition c :
       {WallCondition::kFreeSlip, WallCondition::kNoSlip, WallCondition::kFriction}) {
    SimulationSetup s;
    s.physics.floor = s.physics.ceiling = s.physics.sides = {c, 0.7};
    s.physics.wall_restitution = 0.5 * (u(rng) + 1);
    const StepParams<double> sp = make_step_params<double>(s, 2230.0);
    for (int k = 0; k < 1000; ++k) {
      One q;
      q.x = 0.06 * u(rng), q.y = 0.06 * u(rng), q.z = 0.05 + 0.06 * u(rng);
      q.vx = u(rng), q.vy = u(rng), q.vz = u(rng);
      const double before = q.vx * q.vx + q.vy * q.vy + q.vz * q.vz;
      wall_contact_coulomb(q.view(), sp, 0);
      EXPECT_LE(q.vx * q.vx + q.vy * q.vy + q.vz * q.vz, before * (1 + 1e-15));
    }
  }
}

// A glass body of `size` resting on the floor (its lowest layer at z = 0), no heat or tools, its
// viscosity the clamp's `mu` throughout.
SimulationSetup resting_box(Vec3d size, double mu) {
  SimulationSetup s;
  s.body.shape = BodyShape::kBox;
  s.body.size = size;
  s.body.center = {0, 0, 0.5 * (size.z - s.body.spacing) + 1e-7};
  s.body.holder.kind = HolderKind::kNone;
  s.body.temperature = 1500;  // VFT 85 Pa s: clamped to mu
  s.physics.viscosity_max = mu;
  s.physics.heat = false;
  s.physics.tweezers = false;
  s.solver.backend = BackendKind::kCpu;
  s.solver.precision = Precision::kDouble;
  s.solver.threads = 1;
  return s;
}

struct Motion {
  double x = 0, vx = 0, vy = 0;  // [m], [m/s] centre of mass
};

Motion centre_of_mass(const Snapshot& snap) {
  const auto& r = snap.find("position")->f64;
  const auto& v = snap.find("velocity")->f64;
  Motion m;
  for (int i = 0; i < snap.count; ++i) {
    m.x += r[3 * i] / snap.count;
    m.vx += v[3 * i] / snap.count;
    m.vy += v[3 * i + 1] / snap.count;
  }
  return m;
}

// A 3-layer block of viscous glass (25 Pa s) on a slope of 20 deg: after 0.01 s of settling its
// centre of mass accelerates at g (sin - mu cos) = 1.51 m/s^2 for mu = 0.2 (free slip: g sin =
// 3.36 m/s^2) within 5 %: the settling lattice's small impacts on the floor spend part of the
// normal impulse where |v_t| < mu dv_n (measured +3.7 %). For mu = 0.6 > tan 20 deg it sticks.
double block_acceleration(double mu) {
  SimulationSetup s = resting_box({8e-3, 8e-3, 3e-3}, 25);
  s.physics.surface_tension = false;  // the CSF force does not sum to zero over a discrete body
  const SimulationSetup g = slope(20, WallCondition::kFriction, mu);
  s.physics.gravity_vector = g.physics.gravity_vector;
  s.physics.floor = g.physics.floor;
  std::unique_ptr<Simulation> sim = make_simulation(s);
  for (int k = 0; k < 500; ++k) sim->step({});  // 0.01 s to settle
  const Motion a = centre_of_mass(sim->snapshot());
  for (int k = 0; k < 1500; ++k) sim->step({});
  const Motion b = centre_of_mass(sim->snapshot());
  EXPECT_NEAR(b.vy, 0.0, 1e-6);
  return (b.vx - a.vx) / (1500 * s.solver.dt);
}

TEST(WallContactCoulomb, ABlockSlidesDownAnInclinedGravityAtTheCoulombRate) {
  const double theta = 20 * std::numbers::pi / 180, mu = 0.2;
  const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
  const double sliding = block_acceleration(mu), sticking = block_acceleration(0.6);
  std::printf(
      "block on a 20 deg slope: %.4g m/s^2 at mu 0.2 (Coulomb %.4g), %.3g m/s^2 at mu 0.6\n",
      sliding, expected, sticking);
  EXPECT_NEAR(sliding, expected, 0.05 * expected);
  EXPECT_LT(std::abs(sticking), 0.01 * expected);
}

// [m] Half-width of the footprint: the largest |x| or |y| of the particles touching the floor.
double footprint(const Snapshot& snap, double spacing) {
  const auto& r = snap.find("position")->f64;
  double w = 0;
  for (int i = 0; i < snap.count; ++i)
    if (r[3 * i + 2] < 0.5 * spacing) w = std::max({w, std::abs(r[3 * i]), std::abs(r[3 * i + 1])});
  return w;
}

// A hot 8^3 cube (10 Pa s, Morris surface tension) slumps under gravity for 0.1 s. On the no-slip
// floor (the default) the particles of its base stay where they were: 60 of the 64 within 1e-6 m
// (measured: 0 to rounding); the 4 corners, which the tensile WCSPH pressure of the initial
// lattice's surface lifts above the wall's reach (half a spacing) in the first steps, land 0.27 mm
// inward, towards the body. The footprint (the largest |x|, |y| of a particle within half a spacing
// of the floor) widens only by particles of the second layer rolling down beside the base (measured
// 0.15 mm). On a free-slip floor the base itself spreads: every base particle moves (measured: the
// largest shift 0.89 mm, the footprint 0.88 mm). The symmetric slump carries no horizontal momentum
// either way.
TEST(WallContactCoulomb, ABodyOnANoSlipFloorKeepsItsFootprintWhileItSlumps) {
  double width[2] = {}, height[2] = {}, shift[2] = {}, corner_shift[2] = {};
  int stayed[2] = {}, base = 0;
  for (int slip = 0; slip < 2; ++slip) {
    SimulationSetup s = resting_box({8e-3, 8e-3, 8e-3}, 10);
    // The wall's hold, not the rounding: with akinci2013 (the default since the surface merge)
    // cohesion lifts the base's edge rows above the reach as the cube rounds, and 36 of the 64
    // stay (measured); Morris's CSF, in effect absent at a free surface, leaves the base down.
    s.physics.surface_tension_model = SurfaceTensionModel::kMorris2000;
    if (slip) s.physics.floor.condition = WallCondition::kFreeSlip;
    std::unique_ptr<Simulation> sim = make_simulation(s);
    const Snapshot start = sim->snapshot();
    const double w0 = footprint(start, s.body.spacing);
    ASSERT_NEAR(w0, 3.5e-3, 1e-12);
    for (int k = 0; k < 5000; ++k) sim->step({});
    const Snapshot snap = sim->snapshot();
    width[slip] = footprint(snap, s.body.spacing) - w0;
    const auto& r = snap.find("position")->f64;
    const auto& r0 = start.find("position")->f64;
    base = 0;
    for (int i = 0; i < snap.count; ++i) {
      height[slip] = std::max(height[slip], r[3 * i + 2]);
      if (!(r0[3 * i + 2] < 0.5 * s.body.spacing)) continue;  // not in the base at the start
      ++base;
      const double d = std::hypot(r[3 * i] - r0[3 * i], r[3 * i + 1] - r0[3 * i + 1]);
      const bool corner = std::abs(r0[3 * i]) > 3e-3 && std::abs(r0[3 * i + 1]) > 3e-3;
      (corner ? corner_shift[slip] : shift[slip]) =
          std::max(corner ? corner_shift[slip] : shift[slip], d);
      if (d < 1e-6) ++stayed[slip];
    }
    const Motion m = centre_of_mass(snap);
    EXPECT_LT(std::abs(m.vx) + std::abs(m.vy), 1e-6) << (slip ? "free slip" : "no slip");
  }
  std::printf(
      "in 0.1 s, of the %d base particles: no slip %d stayed (the others but the corners shift at "
      "most %.3g mm, the corners %.3g mm), free slip %d (%.3g mm, %.3g mm); footprint half-width "
      "change %.3g mm / %.3g mm; top %.3g mm / %.3g mm (from 7 mm)\n",
      base, stayed[0], shift[0] * 1e3, corner_shift[0] * 1e3, stayed[1], shift[1] * 1e3,
      corner_shift[1] * 1e3, width[0] * 1e3, width[1] * 1e3, height[0] * 1e3, height[1] * 1e3);
  ASSERT_EQ(base, 64);
  EXPECT_GE(stayed[0], 60);
  EXPECT_LT(shift[0], 1e-6);  // [m] a thousandth of a spacing
  EXPECT_LT(corner_shift[0], 0.3e-3);
  EXPECT_LE(stayed[1], 4);
  EXPECT_GT(shift[1], 0.5e-3);
  EXPECT_LT(width[0], 0.2e-3);  // [m]
  EXPECT_GT(width[1], 3 * width[0]);
  EXPECT_LT(height[0], 6.5e-3);  // both slumped (from 7 mm)
}

// A 6^3 body at 1e6 Pa s (implicit viscosity, dt 2e-4 s) resting on the floor for 0.1 s. On the
// no-slip floor the particles pressed on it are Dirichlet rows of the solve (velocity 0) and the
// body keeps its height within 5 % (measured 3.3 %; on the fixed holder layer of
// ImplicitViscosity.* 0.5 %); on a free-slip floor the wall acts only after the solve and the body
// sinks into it (measured 22 %).
TEST(WallContactCoulomb, AStiffBodyRestsOnANoSlipFloorInsideTheImplicitSolve) {
  double change[2] = {};
  for (int slip = 0; slip < 2; ++slip) {
    SimulationSetup s = resting_box({6e-3, 6e-3, 6e-3}, 1e12);
    s.body.temperature = 1000;  // VFT 4.9e4 Pa s
    s.material.vft_a = -1.8;    // 1e6 Pa s at 1000 degC
    s.physics.freeze_viscosity = 1e12;
    s.physics.viscosity_min = 0.1;
    s.physics.surface_tension = false;
    s.physics.viscosity_solver = ViscositySolver::kImplicit;
    s.solver.dt = 2e-4;
    if (slip) s.physics.floor.condition = WallCondition::kFreeSlip;
    std::unique_ptr<Simulation> sim = make_simulation(s);
    auto top = [](const Snapshot& snap) {
      const auto& r = snap.find("position")->f64;
      double z = 0;
      for (int i = 0; i < snap.count; ++i) z = std::max(z, r[3 * i + 2]);
      return z;
    };
    const double before = top(sim->snapshot());
    for (int k = 0; k < 500; ++k) sim->step({});
    change[slip] = top(sim->snapshot()) / before - 1;
    EXPECT_EQ(sim->stats().viscosity_solve.unconverged, 0);
  }
  std::printf(
      "height change of a 1e6 Pa s body on the floor in 0.1 s: no slip %.3g %%, free "
      "slip %.3g %%\n",
      100 * change[0], 100 * change[1]);
  EXPECT_LT(std::abs(change[0]), 0.05);
}

}  // namespace
}  // namespace gs

// Properties of the terms that have no file of their own tests: the surface heat rates against
// their formulas (2.19, 2.20), the walls, the integrator and the holder.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/cpu/simulation_cpu.h"
#include "core/integrate_symplectic_euler.h"
#include "core/step_params.h"
#include "core/surface_heat_terms.h"
#include "core/wall_contact_coulomb.h"

namespace gs {
namespace {

// [W/(m^2 K)] -> per-step fraction of a surface particle of the default body: A dt / (m c_p).
double per_watt(const SimulationSetup& s) {
  const double a = s.body.spacing, m = s.material.density * a * a * a;
  return a * a * s.solver.dt / (m * s.material.heat_capacity);
}

// (2.19) Newton cooling: the heat flow htc A (T_r - T) over dt, divided by m c_p.
TEST(AirCooling, RateIsTheNewtonHeatFlowOverTheHeatCapacity) {
  SimulationSetup s;
  const StepParams<double> sp = make_step_params<double>(s, 2230.0);
  const double t = 1000, change = AirCooling::add(0.0, sp.surface_heat[0], sp, 0.0, 0.0, 0.0, t);
  const double expected = s.physics.air_heat_transfer * per_watt(s) * (40 - t);
  EXPECT_NEAR(change, expected, 1e-12 * std::abs(expected));
  EXPECT_LT(change, 0);
}

// (2.20) the burner: htc_b A (T_b - T) (1 - r / r_e) over dt / (m c_p) inside r_e, nothing outside
// or while off; two burners add.
TEST(BurnerHeating, RateFallsLinearlyToZeroAtTheFlameRadius) {
  SimulationSetup s;
  StepParams<double> sp = make_step_params<double>(s, 2230.0);
  ToolState tools;
  ToolCommands c;
  c.burners.push_back({{0, 0, 0.03}, 4e-3, 1500, true});
  set_tool_params(sp, tools, c);
  const double full = s.physics.burner_heat_transfer * per_watt(s) * (1500 - 1000);
  auto at = [&](double z) {
    return BurnerHeating::add(0.0, sp.surface_heat[0], sp, 0.0, 0.0, z, 1000.0);
  };
  EXPECT_NEAR(at(0.03), full, 1e-12 * full);
  EXPECT_NEAR(at(0.03 - 1e-3), 0.75 * full, 1e-12 * full);
  EXPECT_EQ(at(0.03 - 4e-3), 0.0);
  c.burners.push_back(c.burners[0]);
  set_tool_params(sp, tools, c);
  EXPECT_NEAR(at(0.03), 2 * full, 1e-12 * full);
  c.burners[0].heat = c.burners[1].heat = false;
  set_tool_params(sp, tools, c);
  EXPECT_EQ(at(0.03), 0.0);
}

// One particle of a view of one.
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

// A particle past a free-slip wall is put on it, keeps `restitution` of its normal velocity
// reversed, and keeps its tangential velocity.
TEST(WallContactCoulomb, FreeSlipReflectionKeepsTangentialVelocity) {
  SimulationSetup s;
  s.physics.wall_restitution = 0.5;
  ASSERT_EQ(s.physics.sides.condition, WallCondition::kFreeSlip);
  ASSERT_EQ(s.physics.ceiling.condition, WallCondition::kFreeSlip);
  const StepParams<double> sp = make_step_params<double>(s, 2230.0);
  One q;
  q.x = -0.06, q.y = 0.01, q.z = 0.02;
  q.vx = -2, q.vy = 0.3, q.vz = -0.2;
  wall_contact_coulomb(q.view(), sp, 0);
  EXPECT_EQ(q.x, -0.05);
  EXPECT_EQ(q.vx, 1.0);
  EXPECT_EQ(q.vy, 0.3);
  EXPECT_EQ(q.vz, -0.2);
  q.z = 0.2, q.vz = 3;  // past the top: reflected down
  wall_contact_coulomb(q.view(), sp, 0);
  EXPECT_EQ(q.z, 0.1);
  EXPECT_EQ(q.vz, -1.5);
  EXPECT_EQ(q.vy, 0.3);
}

// Symplectic Euler under a constant acceleration a: v_N = v_0 + N dt a and
// x_N = x_0 + N dt v_0 + N (N + 1) / 2 dt^2 a (the scheme's exact discrete solution).
TEST(IntegrateSymplecticEuler, ExactOnConstantAcceleration) {
  SimulationSetup s;
  const StepParams<double> sp = make_step_params<double>(s, 2230.0);
  One q;
  q.vx = 0.1, q.az = -9.81;
  const int n = 1000;
  for (int k = 0; k < n; ++k) integrate_symplectic_euler(q.view(), sp, 0);
  const double dt = s.solver.dt;
  EXPECT_NEAR(q.vz, n * dt * -9.81, 1e-12);
  EXPECT_NEAR(q.z, 0.5 * n * (n + 1) * dt * dt * -9.81, 1e-12);
  EXPECT_NEAR(q.x, n * dt * 0.1, 1e-12);
  q.flags = flag::kFixed;  // held: stopped and put
  const double z = q.z;
  integrate_symplectic_euler(q.view(), sp, 0);
  EXPECT_EQ(q.z, z);
  EXPECT_EQ(q.vz, 0.0);
}

// The holder's particles never move, under gravity and the body's own forces, while the rest sags.
TEST(HolderRod, HeldParticlesNeverMove) {
  SimulationSetup s;
  s.body.particles_per_side = 8;
  cpu::CpuSimulation<double> sim(s);
  const Snapshot before = sim.snapshot();
  for (int k = 0; k < 200; ++k) sim.step({});
  const Snapshot after = sim.snapshot();
  const std::vector<double>& x0 = before.find("position")->f64;
  const std::vector<double>& x1 = after.find("position")->f64;
  const std::vector<std::uint32_t>& flags = before.find("flags")->u32;
  int held = 0;
  double moved = 0;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i] & flag::kFixed) {
      ++held;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(x1[3 * i + c], x0[3 * i + c]) << "particle " << i;
    } else {
      moved = std::max(moved, std::abs(x1[3 * i + 2] - x0[3 * i + 2]));
    }
  }
  EXPECT_GT(held, 0);
  EXPECT_GT(moved, 1e-7);  // the free glass did move
}

}  // namespace
}  // namespace gs

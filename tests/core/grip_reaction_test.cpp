// The grip reaction (core/grip_reaction.h): a block of glass held at its base, gripped on top and
// pulled, pushes back on the tweezers against the pull with the glass's viscous resistance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/cpu/simulation_cpu.h"
#include "core/vec3.h"
#include "tests/core/pulled_block.h"

namespace gs {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Pull {
  double viscosity = 25;        // [Pa s] uniform (the clamp of a body above its VFT range)
  Vec3d direction = {0, 0, 1};  // of the pull
  double speed = 0.015;         // [m/s]
  double seconds = 0.015;       // [s] of pulling
  bool gravity = true;
};

struct PullResult {
  Vec3d reaction;   // [N] on the tweezers at the end
  double mass = 0;  // [kg] gripped
  int gripped = 0;
};

// The pulled block (tests/core/pulled_block.h) pulled along `direction`.
PullResult pull(const Pull& p) {
  SimulationSetup s = test::pulled_block_setup(p.viscosity);
  s.physics.gravity = p.gravity;
  auto sim = cpu::make_simulation(s);
  PullResult r;
  const int steps = static_cast<int>(std::lround(p.seconds / s.solver.dt));
  for (int k = 1; k <= steps; ++k)
    sim->step(test::pulled_block_commands(s, p.direction, p.speed, k));
  const StepStats st = sim->stats();
  EXPECT_EQ(st.grip_reaction.size(), 1u);
  r.reaction = st.grip_reaction.at(0);
  r.gripped = st.gripped;
  r.mass = st.gripped * s.material.density * 1e-9;
  return r;
}

TEST(GripReaction, PulledGlassPullsBackWithItsViscousResistance) {
  const Pull up;
  const PullResult r = pull(up);
  ASSERT_GT(r.gripped, 10);
  const double weight = r.mass * 9.81;
  // Against the pull, and (by the block's symmetry about the pull axis) along it.
  EXPECT_LT(r.reaction.z, -weight);
  EXPECT_LT(std::hypot(r.reaction.x, r.reaction.y), 0.05 * std::abs(r.reaction.z));
  // Order of magnitude: the Stokes drag of the gripped ball (radius R = 2 mm, half of it in the
  // glass), 3 pi mu R v, and the extension of the 10 mm column above the holder, 3 mu A v / L.
  const double stokes = 3 * kPi * up.viscosity * 2e-3 * up.speed;
  const double column = 3 * up.viscosity * 1e-4 * up.speed / 8e-3;
  const double viscous = -r.reaction.z - weight;
  std::printf("reaction %.3e N (weight %.2e N of %d particles), Stokes %.2e N, column %.2e N\n",
              -r.reaction.z, weight, r.gripped, stokes, column);
  EXPECT_GT(viscous, std::min(stokes, column) / 3);
  EXPECT_LT(viscous, std::max(stokes, column) * 3);
}

TEST(GripReaction, ViscousPartScalesWithViscosityAndSpeed) {
  Pull base;
  base.gravity = false;
  const double f = -pull(base).reaction.z;
  Pull faster = base;
  faster.speed *= 2;
  Pull thicker = base;
  thicker.viscosity *= 2;
  const double f_speed = -pull(faster).reaction.z, f_mu = -pull(thicker).reaction.z;
  std::printf("F %.3e N, 2v %.3e N, 2 mu %.3e N\n", f, f_speed, f_mu);
  // Stokes flow: the drag is linear in both, here to within 20% (measured 1.68 and 1.72: the block
  // has stretched further at the higher speed, and 50 Pa s runs near the explicit viscous limit).
  EXPECT_NEAR(f_speed / f, 2.0, 0.4);
  EXPECT_NEAR(f_mu / f, 2.0, 0.4);
}

TEST(GripReaction, SidewaysPullIsOpposedAndAnOpenGripFeelsNothing) {
  Pull side;
  side.gravity = false;
  side.direction = {1, 0, 0};
  const Vec3d f = pull(side).reaction;
  EXPECT_LT(f.x, 0);
  EXPECT_LT(std::abs(f.y), 0.05 * std::abs(f.x));
  std::printf("sideways %.3e %.3e %.3e N\n", f.x, f.y, f.z);

  SimulationSetup s;
  s.body.particles_per_side = 6;
  s.solver.backend = BackendKind::kCpu;
  auto sim = cpu::make_simulation(s);
  EXPECT_TRUE(sim->grip_reactions().empty());
  ToolCommands open;
  open.tweezers.push_back({s.body.center, 2e-3, false});
  sim->step(open);
  ASSERT_EQ(sim->grip_reactions().size(), 1u);
  EXPECT_EQ(length(sim->grip_reactions()[0]), 0.0);
}

}  // namespace
}  // namespace gs

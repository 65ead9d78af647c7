#include "core/tweezers_constriction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/cpu/simulation_cpu.h"
#include "core/initial_state.h"
#include "core/step_params.h"
#include "tests/core/pulled_block.h"

namespace gs {
namespace {

// Five particles on the x axis at 0, 1, 2, 3.5 and 5 mm; grip radius 1.5 mm at M = 0.
struct Row {
  float x[5] = {0, 1e-3f, 2e-3f, 3.5e-3f, 5e-3f}, y[5] = {}, z[5] = {};
  float t[5] = {1200, 1200, 1200, 1200, 1200};
  std::uint32_t flags[5] = {};
  SimulationSetup setup;
  StepParams<float> sp = make_step_params<float>(setup, rest_density(setup));
  ToolState state;

  ParticleView<float> view() {
    ParticleView<float> p;
    p.n = 5;
    p.x = x;
    p.y = y;
    p.z = z;
    p.temperature = t;
    p.flags = flags;
    return p;
  }
  void step(Vec3d m, bool grip) {
    ToolCommands c;
    c.tweezers.push_back({m, 1.5e-3, grip});
    set_tool_params(sp, state, c);
    for (int i = 0; i < 5; ++i) TweezersGrip::apply(sp.particle_terms, sp, view(), i);
  }
};

TEST(TweezersConstriction, GripsHotParticlesWithinRadiusAndMarksTheBand) {
  Row r;
  r.t[1] = 800;  // colder than grip_temperature (900)
  r.step({0, 0, 0}, true);
  EXPECT_EQ(r.flags[0], flag::kGripped);
  EXPECT_EQ(r.flags[1], flag::kAdjacent);  // within M_r but too cold
  EXPECT_EQ(r.flags[2], flag::kAdjacent);  // band [M_r, 2 M_r)
  EXPECT_EQ(r.flags[3], 0u);
  // Attraction pulls the band toward S and M (both at 0 now): 2 k_p toward -x.
  const Vec3<float> a = TweezersAttraction::acceleration(r.sp.tool_forces, r.sp, r.view(), 2,
                                                         static_cast<const float*>(nullptr));
  EXPECT_FLOAT_EQ(a.x, -2 * r.sp.tool_forces.attraction);
}

TEST(TweezersConstriction, GrippedParticleOutsideRadiusBecomesAdjacentAndReleaseClearsAll) {
  Row r;
  r.step({0, 0, 0}, true);
  r.x[0] = -2e-3f;  // dragged out of M's grip radius
  r.step({0, 0, 0}, true);
  EXPECT_EQ(r.flags[0], flag::kAdjacent);
  r.x[0] = 0;
  r.step({0, 0, 0}, true);  // grip stays closed: no new particles are gripped
  EXPECT_EQ(r.flags[0] & flag::kGripped, 0u);
  r.step({0, 0, 0}, false);
  r.step({0, 0, 0}, true);  // closes again: grips anew, S moves to the new M
  EXPECT_EQ(r.flags[0], flag::kGripped);
  r.step({3e-3, 0, 0}, true);
  EXPECT_FLOAT_EQ(r.sp.tool[0].sx, 0.0f);  // S stays where this pull started
  EXPECT_FLOAT_EQ(r.sp.tool[0].vx, static_cast<float>(3e-3 / r.setup.solver.dt));
  r.step({3e-3, 0, 0}, false);
  for (std::uint32_t f : r.flags) EXPECT_EQ(f, 0u);
}

// M's motion over the step the grip closes in brought the open jaws there: it does not drag the
// glass they close on (a replayed hand dipping at 0.1 m/s onto the glass pushed a 3 ms step's
// grip 0.3 mm into it and lost 8 of its 36 particles); from the next step the glass follows M.
TEST(TweezersConstriction, TheGripTakesMsVelocityFromTheStepAfterItCloses) {
  Row r;
  r.step({0, 0, 1e-3}, false);
  r.step({0, 0, 0}, true);  // M came down 1 mm while closing
  EXPECT_EQ(r.sp.tool[0].started, 1);
  EXPECT_EQ(r.sp.tool[0].vz, 0.0f);
  r.step({0, 0, 1e-4}, true);
  EXPECT_FLOAT_EQ(r.sp.tool[0].vz, static_cast<float>(1e-4 / r.setup.solver.dt));
}

TEST(TweezersConstriction, GrippedParticlesAreDrawnTowardSOnlyUnderTheThesisRule) {
  for (bool thesis : {false, true}) {
    Row r;
    r.setup.physics.attract_gripped = thesis;
    r.sp = make_step_params<float>(r.setup, rest_density(r.setup));
    r.step({0, 0, 0}, true);
    r.step({1e-3, 0, 0}, true);  // M moved on, S stays at 0: particle 1 is at M, gripped
    ASSERT_EQ(r.flags[1] & flag::kGripped, flag::kGripped);
    const Vec3<float> a = TweezersAttraction::acceleration(r.sp.tool_forces, r.sp, r.view(), 1,
                                                           static_cast<const float*>(nullptr));
    EXPECT_FLOAT_EQ(a.x, thesis ? -r.sp.tool_forces.attraction : 0.0f);  // toward S, or none
  }
}

// Gripped glass rides with M: after a pull every gripped particle has moved by M's displacement,
// whatever the step. Under the thesis's rule each step adds dt^2 k_p toward S, so the lag grows
// with dt (here 1e-6 m at dt 1e-5 s, k_p 200 m/s^2, 50 steps: N dt^2 k_p).
TEST(TweezersConstriction, GrippedParticlesMoveExactlyWithTheTweezers) {
  for (bool thesis : {false, true}) {
    SimulationSetup s = test::pulled_block_setup();
    s.physics.attraction = 200;
    s.physics.attract_gripped = thesis;
    s.solver.precision = Precision::kDouble;
    auto sim = cpu::make_simulation(s);
    const Vec3d up{0, 0, 1};
    const double speed = 0.015;
    sim->step(test::pulled_block_commands(s, up, speed, 1));
    const Snapshot start = sim->snapshot();
    const int steps = 50;
    for (int k = 2; k <= steps + 1; ++k) sim->step(test::pulled_block_commands(s, up, speed, k));
    const Snapshot end = sim->snapshot();
    const double moved = speed * steps * s.solver.dt;
    const std::vector<double>& x0 = start.find("position")->f64;
    const std::vector<double>& x1 = end.find("position")->f64;
    const std::vector<std::uint32_t>& f0 = start.find("flags")->u32;
    const std::vector<std::uint32_t>& f1 = end.find("flags")->u32;
    double worst = 0;
    int gripped = 0;
    for (std::size_t i = 0; i < f0.size(); ++i) {
      if (!(f0[i] & f1[i] & flag::kGripped)) continue;
      ++gripped;
      const double dx = x1[3 * i] - x0[3 * i], dy = x1[3 * i + 1] - x0[3 * i + 1];
      const double dz = x1[3 * i + 2] - x0[3 * i + 2] - moved;
      worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    EXPECT_GT(gripped, 20);
    const double drift = steps * s.solver.dt * s.solver.dt * s.physics.attraction;  // 1e-6 m
    if (thesis)
      EXPECT_NEAR(worst, drift, 0.05 * drift);
    else
      EXPECT_LT(worst, 1e-12);
  }
}

}  // namespace
}  // namespace gs

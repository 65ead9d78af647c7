#include "core/tweezers_constriction.h"

#include <gtest/gtest.h>

#include "core/initial_state.h"
#include "core/step_params.h"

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

}  // namespace
}  // namespace gs

// The grip reaction (core/grip_reaction.h) on the CUDA backend against the CPU reference: the same
// per-particle function and parallel_reduce, on a block gripped on top and pulled up.
#include <gtest/gtest.h>

#include <memory>

#include "core/vec3.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs::test {
namespace {

// As GripReaction.* (tests/core/grip_reaction_test.cpp): a 10^3 block held by its two lowest
// layers at 1000 degC, heat off, 25 Pa s, gripped 1 mm under its top and pulled up at 15 mm/s.
Scene pulled_block() {
  Scene sc;
  SimulationSetup& s = sc.setup;
  s.body.particles_per_side = 10;
  s.body.center = {0, 0, 0.0105};
  s.body.temperature = 1000;
  s.body.holder = {HolderKind::kBottomLayer, 2, 0, 0};
  s.physics.heat = false;
  s.physics.surface_tension = false;
  s.physics.viscosity_min = s.physics.viscosity_max = 25;
  s.physics.attraction = 0;
  s.solver.dt = 1e-5;
  ToolTrack t;
  t.kind = ToolKind::kTweezers;
  t.name = "tweezers";
  t.radius = 2e-3;
  const Vec3d m0 = {0, 0, 0.0105 + 3.5e-3};
  t.keyframes = {{0.0, m0, true}, {0.01, m0 + Vec3d{0, 0, 1.5e-4}, true}};
  sc.tools.push_back(t);
  return sc;
}

TEST(CudaGripReaction, MatchesTheCpu) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene sc = pulled_block();
  const auto cpu = run_scene(sc, BackendKind::kCpu, 1000);
  const auto gpu = run_scene(sc, BackendKind::kCuda, 1000);
  const std::vector<Vec3d> a = cpu->grip_reactions(), b = gpu->grip_reactions();
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_LT(a[0].z, 0);  // against the pull
  // Float on both, different summation orders and FMA contraction on the GPU: 1% of the force.
  EXPECT_LT(length(b[0] - a[0]), 0.01 * length(a[0]))
      << "cpu " << a[0].x << " " << a[0].y << " " << a[0].z << ", cuda " << b[0].x << " " << b[0].y
      << " " << b[0].z;
  EXPECT_EQ(gpu->stats().grip_reaction.size(), 1u);
}

}  // namespace
}  // namespace gs::test

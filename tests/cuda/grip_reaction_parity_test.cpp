// The grip reaction (core/grip_reaction.h) on the CUDA backend against the CPU reference: the same
// per-particle function and parallel_reduce, on a block gripped on top and pulled up.
#include <gtest/gtest.h>

#include <memory>

#include "core/vec3.h"
#include "tests/core/pulled_block.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs::test {
namespace {

TEST(CudaGripReaction, MatchesTheCpu) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene sc = pulled_block_scene();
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

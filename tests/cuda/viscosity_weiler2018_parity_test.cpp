// The implicit viscosity (physics.viscosity.solver: implicit) on the CUDA backend against the CPU:
// the early-grip pull spike with the VFT curve up to 1e8 Pa s. The GPU's dot products group their
// sums differently (core/cuda/cuda_executor.h), so CG's iterates differ by rounding and its stop
// may fall one iteration apart; with the tolerance at 1e-10 that moves a particle by far less than
// 1e-10 |v| dt per step, so the double bound below is rounding plus 1e4x room, and the float bound
// is the float parity test's. A real defect moves particles by the motion itself.
#include <gtest/gtest.h>

#include "tests/cuda/cuda_test_support.h"

namespace gs::test {
namespace {

Scene implicit_scene(Precision precision) {
  Scene scene = early_grip_pull_spike_scene();
  scene.setup.physics.viscosity_solver = ViscositySolver::kImplicit;
  scene.setup.physics.viscosity_max = 1e8;
  scene.setup.physics.freeze_viscosity = 1e9;
  scene.setup.physics.viscosity_tolerance = 1e-10;
  scene.setup.physics.viscosity_max_iterations = 5000;
  scene.setup.solver.precision = precision;
  return scene;
}

TEST(CudaImplicitViscosity, TwentyStepsAgreeWithTheCpu) {
  GS_REQUIRE_CUDA_DEVICE();
  for (const Precision precision : {Precision::kDouble, Precision::kFloat}) {
    const Scene scene = implicit_scene(precision);
    const double s = scene.setup.body.spacing;
    const std::unique_ptr<Simulation> cpu = run_scene(scene, BackendKind::kCpu, 20);
    const std::unique_ptr<Simulation> gpu = run_scene(scene, BackendKind::kCuda, 20);
    const Deviation d = deviation(cpu->snapshot(), gpu->snapshot());
    std::printf("[ parity   ] implicit viscosity (%s, 20 steps): %s; gpu %s\n",
                precision == Precision::kDouble ? "double" : "float", describe(d, s).c_str(),
                describe(gpu->stats().viscosity_solve).c_str());
    EXPECT_LE(d.max_position / s, precision == Precision::kDouble ? 1e-8 : 1e-4);
    EXPECT_EQ(d.flag_mismatches, 0);
    EXPECT_EQ(gpu->stats().viscosity_solve.unconverged, 0);
  }
}

// Straight: 40 steps through a restart point (a dump) at step 20; resumed: 20 steps, a snapshot,
// a fresh simulation restored from it, 20 more.
Deviation straight_against_resumed(const Scene& scene) {
  std::unique_ptr<Simulation> straight = run_scene(scene, BackendKind::kCuda, 20);
  straight->mark_restart_point();
  advance(*straight, scene, 20);
  const Snapshot middle = run_scene(scene, BackendKind::kCuda, 20)->snapshot();
  EXPECT_NE(middle.find("viscosity_warm_start"), nullptr);
  std::unique_ptr<Simulation> resumed = run_scene(scene, BackendKind::kCuda, 0);
  resumed->restore(middle);
  advance(*resumed, scene, 20);
  return deviation(straight->snapshot(), resumed->snapshot());
}

// Block Jacobi: every sum of the solve is a fixed-order reduction, so the GPU repeats itself.
TEST(CudaImplicitViscosity, RestoreThenContinueEqualsAnUninterruptedRunBitForBit) {
  GS_REQUIRE_CUDA_DEVICE();
  Scene scene = implicit_scene(Precision::kFloat);
  scene.setup.physics.viscosity_tolerance = 1e-4;
  scene.setup.physics.viscosity_preconditioner = ViscosityPreconditioner::kBlockJacobi;
  EXPECT_TRUE(straight_against_resumed(scene).bit_identical);
}

// The two-level preconditioner sums into its aggregates with atomics on a GPU (core/
// rigid_aggregates_vanek1996.h), so a resumed run (like any rerun) differs by rounding: bounded
// by the float parity test's 1e-4 spacings.
TEST(CudaImplicitViscosity, RestoreThenContinueWithTwoLevelAgreesToRounding) {
  GS_REQUIRE_CUDA_DEVICE();
  Scene scene = implicit_scene(Precision::kFloat);
  scene.setup.physics.viscosity_tolerance = 1e-4;
  const Deviation d = straight_against_resumed(scene);
  std::printf("[ parity   ] two-level, resumed against straight (float, 40 steps): %s\n",
              describe(d, scene.setup.body.spacing).c_str());
  EXPECT_LE(d.max_position / scene.setup.body.spacing, 1e-4);
  EXPECT_EQ(d.flag_mismatches, 0);
}

}  // namespace
}  // namespace gs::test

// The implicit viscosity (physics.viscosity.solver: implicit) on the CUDA backend against the CPU:
// the early-grip pull spike with the VFT curve up to 1e8 Pa s. The GPU's dot products group their
// sums differently (core/cuda/cuda_executor.h), so CG's iterates differ by rounding and its stop
// may fall one iteration apart; with the tolerance at 1e-10 that moves a particle by far less than
// 1e-10 |v| dt per step, so the double bound below is rounding plus 1e4x room, and the float bound
// is the float parity test's. A real defect moves particles by the motion itself.
#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>

#include "core/thesis_scenes.h"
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

// The solve as one persistent kernel (the default at 4096 particles, core/cuda/
// persistent_executor.h) and pass by pass (fused_loops_up_to 0), each against the CPU.
cuda::Options solve_by_passes() {
  cuda::Options options;
  options.fused_loops_up_to = 0;
  return options;
}

TEST(CudaImplicitViscosity, TwentyStepsAgreeWithTheCpu) {
  GS_REQUIRE_CUDA_DEVICE();
  for (const Precision precision : {Precision::kDouble, Precision::kFloat}) {
    const Scene scene = implicit_scene(precision);
    const double s = scene.setup.body.spacing;
    const std::unique_ptr<Simulation> cpu = run_scene(scene, BackendKind::kCpu, 20);
    for (const auto& [how, options] :
         {std::pair{"one kernel", cuda::Options{}}, std::pair{"by passes", solve_by_passes()}}) {
      const std::unique_ptr<Simulation> gpu = run_scene(scene, BackendKind::kCuda, 20, options);
      const Deviation d = deviation(cpu->snapshot(), gpu->snapshot());
      std::printf("[ parity   ] implicit viscosity (%s, %s, 20 steps): %s; gpu %s\n",
                  precision == Precision::kDouble ? "double" : "float", how, describe(d, s).c_str(),
                  describe(gpu->stats().viscosity_solve).c_str());
      EXPECT_LE(d.max_position / s, precision == Precision::kDouble ? 1e-8 : 1e-4) << how;
      EXPECT_EQ(d.flag_mismatches, 0) << how;
      EXPECT_EQ(gpu->stats().viscosity_solve.unconverged, 0) << how;
    }
  }
}

// The shipped physics (presets/glass.yaml: float, the two-level preconditioner, rigid cold glass)
// through a grip and 80 steps of pull, where the solve is hardest (the gripped particles' coupling
// at 1e4 Pa s): the one-kernel solve against the CPU and against the pass-by-pass one, which must
// take the same iterations within rounding's stop one apart. The solves stop at the shipped
// tolerance (1e-6 of |v_ref|, the whole body's velocity norm), so runs of different summation
// orders part by that, not by rounding: 100 steps of it measured 2e-4 spacings between two runs of
// the pass-by-pass solve (whose atomics change the order from run to run); bound 1e-3.
TEST(CudaImplicitViscosity, OneKernelSolveOfTheShippedPullAgreesWithTheCpu) {
  GS_REQUIRE_CUDA_DEVICE();
  Scene scene = pull_spike_scene();
  ToolTrack& tweezers = scene.tools.at(0);
  const double dt = scene.setup.solver.dt;
  tweezers.keyframes.at(1).time = 20 * dt;
  tweezers.keyframes.at(2).time = 20 * dt + 0.6;
  const int steps = 100;
  const double s = scene.setup.body.spacing;
  const std::unique_ptr<Simulation> cpu = run_scene(scene, BackendKind::kCpu, steps);
  const std::unique_ptr<Simulation> fused = run_scene(scene, BackendKind::kCuda, steps);
  const std::unique_ptr<Simulation> passes =
      run_scene(scene, BackendKind::kCuda, steps, solve_by_passes());
  const ViscositySolveStats f = fused->stats().viscosity_solve, p = passes->stats().viscosity_solve,
                            c = cpu->stats().viscosity_solve;
  const Deviation to_cpu = deviation(cpu->snapshot(), fused->snapshot());
  const Deviation to_passes = deviation(passes->snapshot(), fused->snapshot());
  std::printf(
      "[ parity   ] shipped pull, %d steps: one kernel against cpu %s, against passes %s;"
      " cpu %s; one kernel %s; passes %s\n",
      steps, describe(to_cpu, s).c_str(), describe(to_passes, s).c_str(), describe(c).c_str(),
      describe(f).c_str(), describe(p).c_str());
  EXPECT_GT(f.iterations, 0);
  EXPECT_EQ(f.unconverged, 0);
  EXPECT_LE(to_cpu.max_position / s, 1e-3);
  EXPECT_LE(to_passes.max_position / s, 1e-3);
  EXPECT_EQ(to_cpu.flag_mismatches, 0);
  EXPECT_LE(std::llabs(f.iterations - p.iterations), steps);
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

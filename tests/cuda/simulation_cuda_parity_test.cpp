// The CUDA backend against the CPU reference on the thesis scenes, and the CUDA backend's own
// guarantees: graph replay and direct launches agree bit for bit, a run is reproducible, a
// snapshot restores bit for bit, passes are timed by name, NaN/Inf stops the run.
// Tolerances: docs/cuda.md "Parity tolerances" derives every bound used here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <ostream>

#include "core/error.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs::test {
namespace {

using ::testing::HasSubstr;

// docs/cuda.md "Parity tolerances": CUDA float and CPU float differ by less rounding than CPU
// float and CPU double do (FMA contraction and libm vs CUDA exp, not every operation), so each
// bound is 10x the float-vs-double deviation measured on the CPU for the same scene and horizon
// (10 steps: position max 7.5e-6 spacings, temperature max 2.4e-4 degC; 1,000 steps: position
// mean 1.6e-5 / max 9.0e-5 spacings, temperature mean 2.8e-3 / max 0.15 degC), rounded up. A real
// defect moves particles by the motion itself, ~1 spacing over 1,000 steps.
constexpr double kShortPositionMax = 1e-4;     // [spacings]
constexpr double kShortTemperatureMax = 3e-3;  // [degC]
constexpr double kLongPositionMean = 2e-4;     // [spacings]
constexpr double kLongPositionMax = 1e-3;      // [spacings]
constexpr double kLongTemperatureMean = 3e-2;  // [degC]
constexpr double kLongTemperatureMax = 1.5;    // [degC]
// In double the same 10-step comparison sits at ~1e-14 spacings; these bounds leave 1e4x room.
constexpr double kDoublePositionMax = 1e-10;    // [spacings]
constexpr double kDoubleTemperatureMax = 1e-8;  // [degC]

struct ParityCase {
  const char* name;
  Scene (*scene)();
};

// Test names and ctest show the scene, not the struct's bytes.
void PrintTo(const ParityCase& c, std::ostream* os) {
  *os << c.name;
}

Deviation cpu_vs_cuda(const Scene& scene, long long steps) {
  const std::unique_ptr<Simulation> cpu = run_scene(scene, BackendKind::kCpu, steps);
  const std::unique_ptr<Simulation> gpu = run_scene(scene, BackendKind::kCuda, steps);
  const Deviation d = deviation(cpu->snapshot(), gpu->snapshot());
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::cout << "[ parity   ] " << test->test_suite_name() << "." << test->name() << " ("
            << (scene.setup.solver.precision == Precision::kDouble ? "double" : "float") << ", "
            << steps << " steps): " << describe(d, scene.setup.body.spacing) << "\n";
  return d;
}

// A free surface: Akinci 2013 surface tension, the default offset surface detection with the
// exposed areas, SI heat; a 12^3 body on its holder at 1300 degC under gravity.
Scene free_surface_scene() {
  Scene sc;
  sc.setup.body.particles_per_side = 12;
  sc.setup.body.temperature = 1300;
  sc.setup.body.holder = {HolderKind::kRod, 1, 3.0e-3, 3.0e-3};
  sc.setup.physics.surface_tension_model = SurfaceTensionModel::kAkinci2013;
  return sc;
}

class CudaParity : public ::testing::TestWithParam<ParityCase> {};

TEST_P(CudaParity, TenStepsAgreeWithTheCpuToRounding) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = GetParam().scene();
  const double s = scene.setup.body.spacing;
  const Deviation d = cpu_vs_cuda(scene, 10);
  EXPECT_LE(d.max_position / s, kShortPositionMax);
  EXPECT_LE(d.max_temperature, kShortTemperatureMax);
  EXPECT_EQ(d.flag_mismatches, 0);
}

TEST_P(CudaParity, TenStepsInDoubleAgreeWithTheCpuToDoubleRounding) {
  GS_REQUIRE_CUDA_DEVICE();
  Scene scene = GetParam().scene();
  scene.setup.solver.precision = Precision::kDouble;
  const double s = scene.setup.body.spacing;
  const Deviation d = cpu_vs_cuda(scene, 10);
  EXPECT_LE(d.max_position / s, kDoublePositionMax);
  EXPECT_LE(d.max_temperature, kDoubleTemperatureMax);
  EXPECT_EQ(d.flag_mismatches, 0);
}

TEST_P(CudaParity, ThousandStepsAgreeWithTheCpuWithinTheDerivedTolerance) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = GetParam().scene();
  const double s = scene.setup.body.spacing;
  const Deviation d = cpu_vs_cuda(scene, 1000);
  EXPECT_LE(d.mean_position / s, kLongPositionMean);
  EXPECT_LE(d.max_position / s, kLongPositionMax);
  EXPECT_LE(d.mean_temperature, kLongTemperatureMean);
  EXPECT_LE(d.max_temperature, kLongTemperatureMax);
}

TEST_P(CudaParity, NeighbourPairsAndCountsMatchTheCpuAfterTenSteps) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = GetParam().scene();
  const StepStats cpu = run_scene(scene, BackendKind::kCpu, 10)->stats();
  const StepStats gpu = run_scene(scene, BackendKind::kCuda, 10)->stats();
  // The initial lattice has ~10^4 pairs at exactly h (two spacings apart on an axis), so float
  // rounding decides whether such a pair counts; they carry zero kernel weight either way.
  EXPECT_NEAR(static_cast<double>(gpu.neighbor_pairs), static_cast<double>(cpu.neighbor_pairs),
              1e-2 * static_cast<double>(cpu.neighbor_pairs));
  EXPECT_EQ(gpu.surface, cpu.surface);
  EXPECT_EQ(gpu.frozen, cpu.frozen);
  // The force pass's rigid marks and the labelling: the same pieces and rigid particle-steps.
  EXPECT_EQ(gpu.rigid_pieces, cpu.rigid_pieces);
  EXPECT_EQ(gpu.rigid_particle_steps, cpu.rigid_particle_steps);
  EXPECT_EQ(gpu.gripped, cpu.gripped);
  EXPECT_NEAR(gpu.kinetic_energy, cpu.kinetic_energy, 1e-4 * cpu.kinetic_energy);
}

INSTANTIATE_TEST_SUITE_P(ThesisScenes, CudaParity,
                         ::testing::Values(ParityCase{"CoolingCube", thesis_cooling_cube_scene},
                                           ParityCase{"PullSpike", early_grip_pull_spike_scene},
                                           ParityCase{"FreeSurface", free_surface_scene}),
                         [](const ::testing::TestParamInfo<ParityCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(CudaParityScene, EarlyGripPullSpikeGripsWithinTheThousandSteps) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = early_grip_pull_spike_scene();
  EXPECT_GT(run_scene(scene, BackendKind::kCuda, 1000)->stats().gripped, 0);
}

// The graph path refreshes kernel arguments on replay; any stale argument (tool position, swapped
// buffer) would make it differ from launching every kernel directly.
TEST(CudaGraphs, ReplayEqualsDirectLaunchesBitForBitWhileToolsMove) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = early_grip_pull_spike_scene();
  cuda::Options direct;
  direct.graphs = false;
  const Snapshot graphs = run_scene(scene, BackendKind::kCuda, 400)->snapshot();
  const Snapshot launches = run_scene(scene, BackendKind::kCuda, 400, direct)->snapshot();
  EXPECT_TRUE(deviation(launches, graphs).bit_identical)
      << describe(deviation(launches, graphs), scene.setup.body.spacing);
}

// Lanes per particle change only the order of each particle's neighbour sums: every count must
// agree with one lane per particle as closely as the backends agree with each other.
TEST(CudaLanes, EveryLanesPerParticleCountAgreesWithOneLaneToRounding) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = early_grip_pull_spike_scene();
  const double s = scene.setup.body.spacing;
  cuda::Options one;
  one.lanes_per_particle = 1;
  const Snapshot reference = run_scene(scene, BackendKind::kCuda, 10, one)->snapshot();
  for (const int lanes : {4, 8, 16}) {
    cuda::Options options;
    options.lanes_per_particle = lanes;
    const Deviation d =
        deviation(reference, run_scene(scene, BackendKind::kCuda, 10, options)->snapshot());
    EXPECT_LE(d.max_position / s, kShortPositionMax) << lanes << " lanes: " << describe(d, s);
    EXPECT_LE(d.max_temperature, kShortTemperatureMax) << lanes << " lanes";
    EXPECT_EQ(d.flag_mismatches, 0) << lanes << " lanes";
  }
}

TEST(CudaLanes, ALanesPerParticleCountOtherThan0148Or16IsAnInputError) {
  GS_REQUIRE_CUDA_DEVICE();
  cuda::Options options;
  options.lanes_per_particle = 3;
  try {
    run_scene(early_grip_pull_spike_scene(), BackendKind::kCuda, 0, options);
    FAIL() << "3 lanes per particle was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("must be 0 (automatic), 1, 4, 8 or 16, not 3"));
  }
}

TEST(CudaDeterminism, TwoRunsAreBitIdentical) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = early_grip_pull_spike_scene();
  const Snapshot a = run_scene(scene, BackendKind::kCuda, 300)->snapshot();
  const Snapshot b = run_scene(scene, BackendKind::kCuda, 300)->snapshot();
  EXPECT_TRUE(deviation(a, b).bit_identical);
}

TEST(CudaSnapshot, RestoreThenContinueEqualsAnUninterruptedRunBitForBit) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = early_grip_pull_spike_scene();
  const Snapshot straight = run_scene(scene, BackendKind::kCuda, 300)->snapshot();
  const Snapshot middle = run_scene(scene, BackendKind::kCuda, 180)->snapshot();
  std::unique_ptr<Simulation> resumed = run_scene(scene, BackendKind::kCuda, 0);
  resumed->restore(middle);
  advance(*resumed, scene, 120);
  EXPECT_EQ(resumed->step_index(), 300);
  EXPECT_TRUE(deviation(straight, resumed->snapshot()).bit_identical);
}

// A CUDA snapshot is a valid CPU restart: the restart fields come back unchanged in both
// precisions.
TEST(CudaSnapshot, RestartFieldsRoundTripThroughTheCpuBackendInFloatAndDouble) {
  GS_REQUIRE_CUDA_DEVICE();
  for (const Precision precision : {Precision::kFloat, Precision::kDouble}) {
    Scene scene = thesis_cooling_cube_scene();
    scene.setup.solver.precision = precision;
    const Snapshot gpu = run_scene(scene, BackendKind::kCuda, 20)->snapshot();
    std::unique_ptr<Simulation> cpu = run_scene(scene, BackendKind::kCpu, 0);
    cpu->restore(gpu);
    const Deviation d = deviation(gpu, cpu->snapshot());
    EXPECT_EQ(d.max_position, 0.0);
    EXPECT_EQ(d.max_velocity, 0.0);
    EXPECT_EQ(d.max_temperature, 0.0);
    EXPECT_EQ(d.flag_mismatches, 0);
  }
}

// 200 timed steps record ~3,000 event pairs, more than the timer's pool of 2,048: the totals must
// survive the pool being recycled, and GPU time inside the run cannot exceed its wall time.
TEST(CudaPassTimes, TimedModeNamesEveryPassOfTheRecipeAndGraphModeTimesWholeSteps) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = early_grip_pull_spike_scene();
  cuda::Options timed;
  timed.time_passes = true;
  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<Simulation> sim = run_scene(scene, BackendKind::kCuda, 200, timed);
  const auto passes = sim->pass_times();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::string> names;
  double total = 0;
  for (const auto& [name, seconds] : passes) {
    names.push_back(name);
    total += seconds;
    EXPECT_GT(seconds, 0.0) << name;
  }
  // The recipe's fused passes (core/step.h), in the order they first ran: the derived fields of
  // the state before step 1, then the step's passes, the rigid pieces' among them (the scene's
  // VFT viscosity can freeze glass).
  EXPECT_THAT(names,
              ::testing::ElementsAre("grid", "neighbors+density", "derived fields",
                                     "color+temperature+viscosity+tools", "forces", "rigid labels",
                                     "rigid forces", "integrate", "rigid pieces"));
  EXPECT_LE(total, wall);
  const auto steps = run_scene(scene, BackendKind::kCuda, 20)->pass_times();
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].first, "step");
  EXPECT_GT(steps[0].second, 0.0);
}

TEST(CudaFinite, ANonFiniteStateStopsTheRunWithARunError) {
  GS_REQUIRE_CUDA_DEVICE();
  const Scene scene = thesis_cooling_cube_scene();
  cuda::Options every_step;
  every_step.finite_check_every = 1;
  std::unique_ptr<Simulation> sim = run_scene(scene, BackendKind::kCuda, 2, every_step);
  Snapshot bad = sim->snapshot();
  for (SnapshotField& f : bad.fields)
    if (f.name == "velocity")
      f.f32.back() = std::numeric_limits<float>::quiet_NaN();  // top corner, free
  sim->restore(bad);
  try {
    advance(*sim, scene, 3);
    sim->snapshot();
    FAIL() << "no RunError for a NaN velocity";
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("non-finite state at step"));
  }
}

}  // namespace
}  // namespace gs::test

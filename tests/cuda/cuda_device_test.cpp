// The CUDA backend's errors before anything runs: no usable device, and a run too big for the
// device's memory. Both must be RunErrors with a message that says what is wrong, never a crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "backends/backends.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs {
namespace {

using ::testing::MatchesRegex;
using ::testing::StartsWith;

std::string make_simulation_error(const SimulationSetup& setup) {
  try {
    cuda::make_simulation(setup);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

TEST(CudaDevice, WithoutADeviceMakeSimulationThrowsRunErrorWithTheCudaErrorText) {
  const std::string name = cuda::device_name();
  if (!name.empty()) GTEST_SKIP() << "a CUDA device is present (" << name << ")";
  EXPECT_THAT(make_simulation_error(thesis_cooling_cube_scene().setup),
              StartsWith("no usable CUDA device: "));
}

TEST(CudaDevice, WithoutADeviceAutoFallsBackToTheCpu) {
  if (!cuda::device_name().empty()) GTEST_SKIP() << "a CUDA device is present";
  SimulationSetup setup = thesis_cooling_cube_scene().setup;
  setup.solver.backend = BackendKind::kAuto;
  EXPECT_THAT(make_simulation(setup)->backend_name(), StartsWith("cpu"));
}

TEST(CudaDevice, NameIsReportedAndAutoPicksCuda) {
  GS_REQUIRE_CUDA_DEVICE();
  SimulationSetup setup = thesis_cooling_cube_scene().setup;
  setup.solver.backend = BackendKind::kAuto;
  EXPECT_THAT(make_simulation(setup)->backend_name(), StartsWith("cuda (" + cuda::device_name()));
}

// 1200^3 = 1.728e9 particles need ~250 GiB: more than any single GPU has.
TEST(CudaDevice, MoreParticlesThanDeviceMemoryHoldsIsRunErrorWithBothSizes) {
  GS_REQUIRE_CUDA_DEVICE();
  SimulationSetup setup = thesis_cooling_cube_scene().setup;
  setup.body.particles_per_side = kMaxParticlesPerSide;  // 894^3: the most a scene may ask
  setup.body.center = {0, 0, 0.7};
  setup.physics.domain_min = {-1, -1, 0};
  setup.physics.domain_max = {1, 1, 2};
  EXPECT_THAT(make_simulation_error(setup),
              MatchesRegex("714516984 particles need [0-9]+\\.[0-9][0-9] GiB of device memory, "
                           "[0-9]+\\.[0-9][0-9] GiB free"));
}

}  // namespace
}  // namespace gs

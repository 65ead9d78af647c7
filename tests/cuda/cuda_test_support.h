// Shared pieces of the CUDA tests and benchmark: the skip when no device is usable, scene runs on
// either backend, and how far two snapshots of one setup are apart.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/cuda/cuda_backend.h"
#include "core/simulation.h"
#include "core/snapshot.h"
#include "core/thesis_scenes.h"

// Every GPU test starts with this: a visible skip, never a failure, where no device is usable.
#define GS_REQUIRE_CUDA_DEVICE()                                             \
  do {                                                                       \
    if (::gs::cuda::device_name().empty()) GTEST_SKIP() << "no CUDA device"; \
  } while (false)

namespace gs::test {

// thesis_pull_spike_scene with its timeline compressed so the grip closes at step 200 and pulls at the
// scene's own speed: 1,000 steps then cover burner, grip and pull (the original grips at 0.2 s).
Scene early_grip_pull_spike_scene();

// Builds the setup on `backend` (kCpu or kCuda with `options`) and runs `steps` steps of the scene.
std::unique_ptr<Simulation> run_scene(const Scene& scene, BackendKind backend, long long steps,
                                      const cuda::Options& options = {});
// Runs `steps` more steps of the scene on an existing simulation.
void advance(Simulation& sim, const Scene& scene, long long steps);

// The CPU backend's sort_by_cell (core/cpu/openmp_executor.h), the reference order for the GPU's.
void cpu_sort_by_cell(int n, int cells, const int* cell, const std::int32_t* id, int* cell_start,
                      int* order);

// The CPU backend's parallel_reduce (core/cpu/openmp_executor.h, 2 threads), the reference for the
// GPU's: the sum and the largest value of x.
double cpu_sum(const std::vector<double>& x);
float cpu_sum(const std::vector<float>& x);
float cpu_max(const std::vector<float>& x);

// How far snapshot b is from snapshot a (same setup, same precision).
struct Deviation {
  double mean_position = 0, max_position = 0;        // [m] |x_b - x_a| over particles
  double max_velocity = 0;                           // [m/s] |v_b - v_a|
  double mean_temperature = 0, max_temperature = 0;  // [degC] |T_b - T_a|; 0 without heat
  int flag_mismatches = 0;                           // particles whose flags differ
  bool bit_identical = false;                        // every field value equal bit for bit
};
Deviation deviation(const Snapshot& a, const Snapshot& b);
std::string describe(const Deviation& d, double spacing);

}  // namespace gs::test

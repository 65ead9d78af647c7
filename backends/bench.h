// Throughput benchmark of any backend on a setup: steps per second and where the time goes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/simulation.h"
#include "core/thesis_scenes.h"

namespace gs {

struct BenchResult {
  int particles = 0;
  double steps_per_s = 0;
  double particle_steps_per_s = 0;
  double simulated_s_per_s = 0;                              // [-] simulated time per wall second
  long long neighbor_pairs = 0;                              // after the timed steps
  ViscositySolveStats viscosity_solve;                       // implicit viscosity, all steps
  std::vector<std::pair<std::string, double>> pass_seconds;  // [s] per pass over the timed steps
};

// Runs warmup_steps untimed, then `steps` timed, driving the tools of bench_scene scaled to the
// setup's body (burner on top, tweezers pull).
BenchResult run_bench(const SimulationSetup& setup, int warmup_steps, int steps);
// The same with the scene's own tool tracks.
BenchResult run_bench(const Scene& scene, int warmup_steps, int steps);

}  // namespace gs

// glasssim_cuda_bench: throughput of the CUDA backend on the benchmark scene (core/thesis_scenes.h,
// all thesis physics, burner and tweezers) at 4096, ~1M and ~4M particles, in three launch modes,
// plus where the time goes per pass. Prints markdown tables (tools/gpu-check shows them).
// Usage: glasssim_cuda_bench [particles_per_side ...]   (default: 16 100 159)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "backends/bench.h"
#include "core/error.h"
#include "tests/cuda/cuda_test_support.h"

namespace {

using gs::Scene;

struct Timing {
  double steps_per_s = 0;
  double particle_steps_per_s = 0;
};

// Median over `repeats` timed runs of `steps` steps after a warm-up; each run ends when the GPU is
// done (pass_times() waits for it).
Timing time_mode(const Scene& scene, const gs::cuda::Options& options, int warmup, int steps,
                 int repeats) {
  gs::SimulationSetup setup = scene.setup;
  setup.solver.backend = gs::BackendKind::kCuda;
  std::unique_ptr<gs::Simulation> sim = gs::cuda::make_simulation(setup, options);
  gs::test::advance(*sim, scene, warmup);
  sim->pass_times();
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    gs::test::advance(*sim, scene, steps);
    sim->pass_times();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(steps / wall);
  }
  std::sort(rates.begin(), rates.end());
  Timing t;
  t.steps_per_s = rates[rates.size() / 2];
  t.particle_steps_per_s = t.steps_per_s * sim->count();
  return t;
}

void print_passes(const Scene& scene, const char* name, int warmup, int steps) {
  gs::SimulationSetup setup = scene.setup;
  setup.solver.backend = gs::BackendKind::kCuda;
  gs::cuda::Options options;
  options.time_passes = true;
  std::unique_ptr<gs::Simulation> sim = gs::cuda::make_simulation(setup, options);
  gs::test::advance(*sim, scene, warmup);
  const auto before = sim->pass_times();
  gs::test::advance(*sim, scene, steps);
  const auto after = sim->pass_times();
  // "PASS > PART" entries (the passes of a one-kernel loop) are inside PASS already.
  const auto is_part = [](const std::string& name) {
    return name.find(" > ") != std::string::npos;
  };
  double total = 0;
  for (std::size_t k = 0; k < after.size(); ++k)
    if (!is_part(after[k].first))
      total += after[k].second - (k < before.size() ? before[k].second : 0.0);
  std::printf(
      "\n%d particles, %s, per pass (timed mode, CUDA events, %d steps; %.1f CG "
      "iterations per step):\n\n",
      sim->count(), name, steps, sim->stats().viscosity_solve.mean_iterations());
  std::printf("| pass | us/step | share |\n| --- | --- | --- |\n");
  for (std::size_t k = 0; k < after.size(); ++k) {
    const double s = after[k].second - (k < before.size() ? before[k].second : 0.0);
    std::printf("| %s | %.2f | %.1f%% |\n", after[k].first.c_str(), 1e6 * s / steps,
                100.0 * s / total);
  }
  std::printf("| total | %.2f | |\n", 1e6 * total / steps);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sides;
  for (int a = 1; a < argc; ++a) sides.push_back(std::atoi(argv[a]));
  if (sides.empty()) sides = {16, 100, 159};
  try {
    const std::string device = gs::cuda::device_name();
    if (device.empty()) {
      std::fprintf(stderr, "glasssim_cuda_bench: no CUDA device\n");
      return 1;
    }
    std::printf("device: %s\n\n", device.c_str());
    std::printf("| particles | mode | steps/s | particle-steps/s |\n| --- | --- | --- | --- |\n");
    for (const int side : sides) {
      const Scene scene = gs::bench_scene(side);
      const long long n = 1ll * side * side * side;
      // About 2 s of GPU work per mode at the targets (20k steps/s small, 1e9 particle-steps/s
      // big).
      const int steps = n <= 100000 ? 4000 : std::max(20, static_cast<int>(4e8 / n));
      const int warmup = std::max(10, steps / 10);
      gs::cuda::Options graphs, direct;
      direct.graphs = false;
      for (const auto& [name, options] :
           {std::pair{"graphs", graphs}, std::pair{"direct", direct}}) {
        const Timing t = time_mode(scene, options, warmup, steps, 5);
        std::printf("| %lld | %s | %.0f | %.3g |\n", n, name, t.steps_per_s,
                    t.particle_steps_per_s);
      }
      // The lanes-per-particle choice (0 = automatic) against each fixed one.
      for (const int lanes : {1, 4, 8, 16}) {
        if (n > 100000 && lanes > 1) break;
        gs::cuda::Options fixed;
        fixed.lanes_per_particle = lanes;
        const Timing t = time_mode(scene, fixed, warmup, steps, 5);
        std::printf("| %lld | graphs, %d lanes per particle | %.0f | %.3g |\n", n, lanes,
                    t.steps_per_s, t.particle_steps_per_s);
      }
      gs::SimulationSetup setup = scene.setup;
      setup.solver.backend = gs::BackendKind::kCuda;
      const gs::BenchResult r = gs::run_bench(setup, warmup, steps);
      std::printf("| %lld | run_bench (backends/bench.h) | %.0f | %.3g |\n", n, r.steps_per_s,
                  r.particle_steps_per_s);
      std::fflush(stdout);
    }
    for (const int side : sides) {
      const long long n = 1ll * side * side * side;
      print_passes(gs::bench_scene(side), "all thesis physics", 20, n <= 100000 ? 500 : 20);
      print_passes(gs::implicit_bench_scene(side), "implicit viscosity to 1e8", 20,
                   n <= 100000 ? 200 : 10);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glasssim_cuda_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

#include "backends/bench.h"

#include <chrono>

#include "backends/backends.h"

namespace gs {

BenchResult run_bench(const SimulationSetup& setup, int warmup_steps, int steps) {
  Scene scene = bench_scene(setup.body.particles_per_side);
  const SimulationSetup scaled = scene.setup;
  scene.setup = setup;
  // Tools follow the body wherever the setup puts it.
  const Vec3d shift = setup.body.center - scaled.body.center;
  for (HeatPass& hp : scene.heat_passes) {
    hp.from += shift;
    hp.to += shift;
  }
  for (ToolTrack& t : scene.tools)
    for (ToolKeyframe& k : t.keyframes) k.position += shift;
  return run_bench(scene, warmup_steps, steps);
}

BenchResult run_bench(const Scene& scene, int warmup_steps, int steps) {
  std::unique_ptr<Simulation> sim = make_simulation(scene.setup);
  for (int s = 0; s < warmup_steps; ++s) sim->step(scene.commands_at(sim->time() + sim->next_dt()));
  const std::vector<std::pair<std::string, double>> before = sim->pass_times();
  const double t_before = sim->time();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) sim->step(scene.commands_at(sim->time() + sim->next_dt()));
  // pass_times() waits for an asynchronous backend's queued work, so it comes before the clock.
  const std::vector<std::pair<std::string, double>> after = sim->pass_times();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BenchResult r;
  r.particles = sim->count();
  r.steps_per_s = steps / wall;
  r.particle_steps_per_s = r.steps_per_s * r.particles;
  r.simulated_s_per_s = (sim->time() - t_before) / wall;
  const StepStats stats = sim->stats();
  r.neighbor_pairs = stats.neighbor_pairs;
  r.viscosity_solve = stats.viscosity_solve;
  for (const auto& [name, seconds] : after) {
    double earlier = 0;
    for (const auto& [n0, s0] : before)
      if (n0 == name) earlier = s0;
    r.pass_seconds.emplace_back(name, seconds - earlier);
  }
  return r;
}

}  // namespace gs

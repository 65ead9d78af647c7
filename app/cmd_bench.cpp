// `glasssim bench`: steps/s and particle-steps/s of the thesis scene with all physics on, the cost
// of the optional modules, and (with --render) milliseconds per frame.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/version.h"
#include "backends/backends.h"
#include "backends/bench.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "render/device_volume.h"
#include "render/render_bench.h"
#include "render/snapshot_particles.h"

namespace gs::app {
namespace {

struct BenchArgs {
  std::string backend = "auto";
  std::vector<long long> particles;
  double seconds = 2.0;
  bool json = false, render = false;
};

struct Row {
  std::string label;
  BenchResult result;
};

// Times enough steps to fill about `seconds` of wall time, after a short probe.
BenchResult timed(const SimulationSetup& setup, double seconds) {
  const BenchResult probe = run_bench(setup, 3, 5);
  const double wanted = std::clamp(seconds * probe.steps_per_s, 10.0, 200000.0);
  return run_bench(setup, 10, static_cast<int>(wanted));
}

SimulationSetup bench_setup(int side, BackendKind backend) {
  SimulationSetup setup = bench_scene(side).setup;
  setup.solver.backend = backend;
  return setup;
}

void print_row_text(const Row& row) {
  const BenchResult& r = row.result;
  std::printf("%-34s %9d %12.1f %14.4g %14lld\n", row.label.c_str(), r.particles, r.steps_per_s,
              r.particle_steps_per_s, r.neighbor_pairs);
}

void print_passes(const BenchResult& r) {
  double total = 0;
  for (const auto& pass : r.pass_seconds) total += pass.second;
  std::printf("  where the time goes (%d particles):\n", r.particles);
  for (const auto& [name, seconds] : r.pass_seconds)
    std::printf("    %-16s %6.1f %%\n", name.c_str(), total > 0 ? 100 * seconds / total : 0.0);
}

void print_json(const std::vector<Row>& rows, const std::string& backend) {
  std::printf(
      "{\"glasssim_version\": \"%s\", \"build\": \"%s\", \"backend\": \"%s\", \"results\": [",
      kVersion, build_description(cuda_built()).c_str(), backend.c_str());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const BenchResult& r = rows[i].result;
    std::printf(
        "%s\n  {\"label\": \"%s\", \"particles\": %d, \"steps_per_s\": %.6g, "
        "\"particle_steps_per_s\": %.6g, \"neighbor_pairs\": %lld, "
        "\"viscosity_iterations_mean\": %.6g, \"viscosity_iterations_max\": %d, "
        "\"viscosity_residual\": %.6g, \"pass_seconds\": {",
        i ? "," : "", rows[i].label.c_str(), r.particles, r.steps_per_s, r.particle_steps_per_s,
        r.neighbor_pairs, r.viscosity_solve.mean_iterations(), r.viscosity_solve.max_iterations,
        r.viscosity_solve.last_residual);
    for (std::size_t k = 0; k < r.pass_seconds.size(); ++k)
      std::printf("%s\"%s\": %.6g", k ? ", " : "", r.pass_seconds[k].first.c_str(),
                  r.pass_seconds[k].second);
    std::printf("}}");
  }
  std::printf("\n]}\n");
}

// Frames of the pulled 16^3 bench scene simulated on CUDA, splatted on the GPU into the texture of
// the NVIDIA EGL device (the path `run` takes there), camera 8 cm in front of the body's centre.
void bench_render_cuda(const RenderSpec& spec) {
  const Scene scene = bench_scene(16);
  SimulationSetup setup = scene.setup;
  setup.solver.backend = BackendKind::kCuda;
  std::unique_ptr<Simulation> sim = make_simulation(setup);
  for (int s = 0; s < 300; ++s) sim->step(scene.commands_at(sim->time() + sim->next_dt()));
  const double h = support_radius(setup);
  render::SnapshotParticles particles;
  const render::ParticlesView view =
      particles.view(sim->snapshot(), h, setup.body.spacing, setup.body.temperature);
  Vec3d lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (int i = 0; i < view.count; ++i) {
    const float* p = view.position + 3 * i;
    lo = {std::min(lo.x, double(p[0])), std::min(lo.y, double(p[1])), std::min(lo.z, double(p[2]))};
    hi = {std::max(hi.x, double(p[0])), std::max(hi.y, double(p[1])), std::max(hi.z, double(p[2]))};
  }
  const Vec3d centre = (lo + hi) * 0.5;
  CameraSpec lens;
  lens.keyframes = {CameraKeyframe{0, centre + Vec3d{0, -0.08, 0.01}, centre}};
  const LightSpec light;
  RenderSpec egl = spec;
  egl.gl = GlChoice::kEgl;
  std::unique_ptr<render::DeviceVolume> volume =
      render::make_device_volume(*sim, h, setup.body.spacing, setup.body.temperature);
  if (!volume) throw RunError("bench --render: the CUDA backend's state is not on a device");
  const auto draw = [&](render::FrameRenderer& renderer,
                        bool pipelined) -> std::optional<render::Image> {
    const CameraKeyframe camera = render::camera_at(lens, 0);
    const LightKeyframe lamp = render::light_at(light, 0);
    if (pipelined) return renderer.submit(*volume, camera, lens, lamp, light);
    return renderer.render(*volume, camera, lens, lamp, light);
  };
  const std::string source = "pulled 16^3 bench scene, CUDA splat";
  std::printf("%s", render::format_bench(render::bench_render(egl, 10, draw, source)).c_str());
  // As `run` with a frame every step: the pull goes on between frames.
  const render::BenchBetween step{
      "one simulation step", [&] { sim->step(scene.commands_at(sim->time() + sim->next_dt())); }};
  std::printf("%s",
              render::format_bench(render::bench_render(egl, 100, draw, source, step)).c_str());
  const auto t = std::chrono::steady_clock::now();
  for (int s = 0; s < 100; ++s) step.run();
  sim->stats();  // reads the state back: the steps have finished
  std::printf(
      "  the same simulation step without frames: %.3f ms wall (100 steps)\n",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count() /
          100);
}

int bench(const BenchArgs& args) {
  const BackendKind backend = args.backend == "cpu"    ? BackendKind::kCpu
                              : args.backend == "cuda" ? BackendKind::kCuda
                                                       : BackendKind::kAuto;
  std::vector<int> sides;
  for (long long n : args.particles) sides.push_back(static_cast<int>(std::lround(std::cbrt(n))));
  if (sides.empty()) sides = {16, 32, 64};

  std::vector<Row> rows;
  std::string backend_name;
  for (int side : sides) {
    const SimulationSetup setup = bench_setup(side, backend);
    backend_name = make_simulation(setup)->backend_name();
    rows.push_back({std::to_string(side) + "^3, all thesis physics", timed(setup, args.seconds)});
  }
  // Model only what the scene requires: the same scene without heat and surface tension.
  SimulationSetup lean = bench_setup(sides.front(), backend);
  lean.physics.heat = false;
  lean.physics.surface_tension = false;
  rows.push_back({std::to_string(sides.front()) + "^3, heat + surface tension off",
                  timed(lean, args.seconds)});
  const std::size_t lean_row = rows.size() - 1;
  // The implicit viscosity solve at every size (implicit_bench_scene).
  const std::size_t implicit_rows = rows.size();
  for (int side : sides) {
    SimulationSetup implicit = implicit_bench_scene(side).setup;
    implicit.solver.backend = backend;
    rows.push_back(
        {std::to_string(side) + "^3, implicit viscosity to 1e8", timed(implicit, args.seconds)});
  }

  if (args.json) {
    print_json(rows, backend_name);
  } else {
    std::printf("glasssim bench on %s (thesis scene: burner + tweezers pull)\n",
                backend_name.c_str());
    std::printf("%-34s %9s %12s %14s %14s\n", "scene", "particles", "steps/s", "particle-steps/s",
                "pairs/step");
    for (const Row& row : rows) print_row_text(row);
    const double full = rows.front().result.steps_per_s, off = rows[lean_row].result.steps_per_s;
    std::printf("heat + surface tension off: %.2fx the steps/s of all physics on\n", off / full);
    std::printf("thesis (GTX 470, 4096 particles, particles only): 163 steps/s\n");
    for (const Row& row : rows)
      if (row.result.particles == 4096 && &row < &rows[lean_row])
        std::printf("ratio to the thesis at 4096 particles: %.1fx\n",
                    row.result.steps_per_s / 163.0);
    for (std::size_t k = implicit_rows; k < rows.size(); ++k)
      std::printf("%s: %s\n", rows[k].label.c_str(),
                  describe(rows[k].result.viscosity_solve).c_str());
    print_passes(rows.front().result);
  }
  if (args.render) {
    const RenderSpec spec;
    std::printf("%s", render::format_bench(render::bench_render(spec, 10)).c_str());
    if (backend_name.rfind("cuda", 0) == 0) bench_render_cuda(spec);
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& cli, Command& chosen) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* b = cli.add_subcommand(
      "bench", "Benchmark the thesis scene: steps/s, particle-steps/s, pairs, time per pass");
  b->add_option("--backend", args->backend, "Simulation backend")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}))
      ->capture_default_str();
  b->add_option("--particles", args->particles,
                "Particle counts to time (rounded to cubes) [4096 32768 262144]")
      ->check(CLI::Range(8LL, static_cast<long long>(kMaxParticlesPerSide) * kMaxParticlesPerSide *
                                  kMaxParticlesPerSide));
  b->add_option("--seconds", args->seconds, "Wall time to spend per measurement")
      ->check(CLI::Range(0.05, 600.0))
      ->capture_default_str();
  b->add_flag("--json", args->json, "Print JSON instead of a table");
  b->add_flag("--render", args->render, "Also time rendering: ms per frame, splat/march/readback");
  b->callback([args, &chosen] { chosen = [args] { return bench(*args); }; });
}

}  // namespace gs::app

#include "app/driven_command.h"

#include <utility>

#include <algorithm>
#include <cstdio>

#include "backends/bench.h"
#include "io/falcon/falcon_clock.h"
#include "io/scenario_yaml.h"

namespace gs::app {

void add_driven_run_options(CLI::App* command, DrivenRunArgs& args) {
  command
      ->add_option("--scenario", args.scenario,
                   "Scenario YAML file (its falcon: block maps the device into the scene)")
      ->type_name("SCENARIO.yaml")
      ->required();
  command
      ->add_option("--out", args.out,
                   "Output directory (default: the scenario's outputs.directory)")
      ->type_name("DIR");
  command->add_option("--backend", args.backend, "Simulation backend (default: solver.backend)")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  command->add_option("--gl", args.gl, "GL context for frames (default: render.gl)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
  command->add_option("--steps", args.steps, "Length of the run in steps (default: solver.steps)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--set", args.sets, "Override a scenario field: key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  command->add_flag("--quiet", args.quiet, "No progress on stderr");
}

namespace {

// Simulated seconds per wall second of the scenario's setup on its backend, from about a quarter
// of a second of bench steps (after a few untimed ones: a GPU captures its graph then).
double measured_capacity(const Scenario& s) {
  const SimulationSetup& setup = s;
  BenchResult r = run_bench(setup, 3, 10);
  const int steps = static_cast<int>(std::clamp(0.25 * r.steps_per_s, 10.0, 20000.0));
  if (steps > 10) r = run_bench(setup, 3, steps);
  return r.simulated_s_per_s;
}

}  // namespace

void choose_driven_run(Command& chosen, std::shared_ptr<const DrivenRunArgs> args,
                       const std::string& command_line, const std::string& command_name,
                       std::function<ToolDriver(const Scenario&, double time_scale)> make_driver) {
  chosen = [args = std::move(args), command_line, command_name,
            make_driver = std::move(make_driver)] {
    // --backend, --gl and --steps are --set overrides with their own flags, as in `run`.
    std::vector<std::string> overrides = args->sets;
    if (!args->backend.empty()) overrides.push_back("solver.backend=" + args->backend);
    if (!args->gl.empty()) overrides.push_back("render.gl=" + args->gl);
    if (args->steps >= 0) overrides.push_back("solver.steps=" + std::to_string(args->steps));
    const Scenario scenario = load_scenario(args->scenario, overrides);
    const double capacity = measured_capacity(scenario);
    const double time_scale = falcon::choose_time_scale(capacity);
    if (time_scale == 1)
      std::fprintf(stderr, "%s: real time (the backend simulates %.3g s per wall second)\n",
                   command_name.c_str(), capacity);
    else
      std::fprintf(stderr,
                   "%s: slow motion 1:%.0f: the backend simulates %.3g s per wall second, so one "
                   "simulated second takes %.0f wall seconds%s\n",
                   command_name.c_str(), 1 / time_scale, capacity, 1 / time_scale,
                   command_name == "live"
                       ? "; device time is scaled by the same factor (move the "
                         "grip that much slower for the glass to see real speeds)"
                       : "");
    const ToolDriver driver = make_driver(scenario, time_scale);
    RunOptions options;
    options.out_dir = args->out;
    options.quiet = args->quiet;
    options.command_line = command_line;
    return run_scenario(scenario, driver, options);
  };
}

}  // namespace gs::app

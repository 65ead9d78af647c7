#include "app/driven_command.h"

#include <utility>

#include "io/scenario_yaml.h"

namespace gs::app {

void add_driven_run_options(CLI::App* command, DrivenRunArgs& args) {
  command
      ->add_option("--scenario", args.scenario,
                   "Scenario YAML file (its falcon: block maps the device into the scene)")
      ->required();
  command->add_option("--out", args.out,
                      "Output directory (default: the scenario's outputs.directory)");
  command->add_option("--backend", args.backend, "Simulation backend (default: solver.backend)")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  command->add_option("--gl", args.gl, "GL context for frames (default: render.gl)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
  command->add_option("--steps", args.steps, "Length of the run in steps (default: solver.steps)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--set", args.sets, "Override a scenario field: key.path=value (repeatable)");
  command->add_flag("--quiet", args.quiet, "No progress on stderr");
}

void choose_driven_run(Command& chosen, std::shared_ptr<const DrivenRunArgs> args,
                       const std::string& command_line,
                       std::function<ToolDriver(const Scenario&)> make_driver) {
  chosen = [args = std::move(args), command_line, make_driver = std::move(make_driver)] {
    // --backend, --gl and --steps are --set overrides with their own flags, as in `run`.
    std::vector<std::string> overrides = args->sets;
    if (!args->backend.empty()) overrides.push_back("solver.backend=" + args->backend);
    if (!args->gl.empty()) overrides.push_back("render.gl=" + args->gl);
    if (args->steps >= 0) overrides.push_back("solver.steps=" + std::to_string(args->steps));
    const Scenario scenario = load_scenario(args->scenario, overrides);
    const ToolDriver driver = make_driver(scenario);
    RunOptions options;
    options.out_dir = args->out;
    options.quiet = args->quiet;
    options.command_line = command_line;
    return run_scenario(scenario, driver, options);
  };
}

}  // namespace gs::app

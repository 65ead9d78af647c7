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
  command->add_option("--set", args.sets, "Override a scenario field: key.path=value (repeatable)");
  command->add_flag("--quiet", args.quiet, "No progress on stderr");
}

void choose_driven_run(Command& chosen, std::shared_ptr<const DrivenRunArgs> args,
                       const std::string& command_line,
                       std::function<ToolDriver(const Scenario&)> make_driver) {
  chosen = [args = std::move(args), command_line, make_driver = std::move(make_driver)] {
    const Scenario scenario = load_scenario(args->scenario, args->sets);
    const ToolDriver driver = make_driver(scenario);
    RunOptions options;
    options.out_dir = args->out;
    options.quiet = args->quiet;
    options.command_line = command_line;
    return run_scenario(scenario, driver, options);
  };
}

}  // namespace gs::app

// `glasssim replay LOG --scenario BASE.yaml`: a recorded Falcon session drives the tools.
#include <memory>

#include "app/commands.h"
#include "app/run_loop.h"
#include "io/falcon/falcon_driver.h"
#include "io/scenario_yaml.h"

namespace gs::app {

// The whole log is read and validated before anything runs; its samples map through the
// scenario's falcon block. The scenario's heat passes burn as bench torches; its tools are unused.
ToolDriver replay_driver(const Scenario& scenario, const std::string& log_path) {
  auto replay = std::make_shared<const falcon::FalconDriver>(falcon::read_falcon_log(log_path),
                                                             scenario.falcon);
  ToolDriver driver;
  driver.commands = [replay, &scenario](double t) {
    return falcon::with_bench_torches(replay->at(t), scenario.heat_passes, t);
  };
  return driver;
}

void add_replay_command(CLI::App& cli, Command& chosen, const std::string& command_line) {
  struct Args {
    std::string log, scenario, out;
    std::vector<std::string> sets;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* replay = cli.add_subcommand(
      "replay", "Run a scenario with a recorded Falcon session driving the tools");
  replay->add_option("log", args->log, "Falcon log (CSV, docs/falcon-log.md)")->required();
  replay
      ->add_option("--scenario", args->scenario,
                   "Scenario YAML file (its falcon: block maps "
                   "the device into the scene)")
      ->required();
  replay->add_option("--out", args->out,
                     "Output directory (default: the scenario's outputs.directory)");
  replay->add_option("--set", args->sets, "Override a scenario field: key.path=value (repeatable)");
  replay->add_flag("--quiet", args->quiet, "No progress on stderr");
  replay->callback([args, &chosen, command_line] {
    chosen = [args, command_line] {
      const Scenario scenario = load_scenario(args->scenario, args->sets);
      const ToolDriver driver = replay_driver(scenario, args->log);
      RunOptions options;
      options.out_dir = args->out;
      options.quiet = args->quiet;
      options.command_line = command_line;
      return run_scenario(scenario, driver, options);
    };
  });
}

}  // namespace gs::app

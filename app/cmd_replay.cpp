// `glasssim replay LOG --scenario BASE.yaml`: a recorded Falcon session drives the tools.
#include <memory>

#include "app/commands.h"
#include "app/driven_command.h"
#include "app/run_loop.h"
#include "io/falcon/falcon_clock.h"
#include "io/falcon/falcon_driver.h"

namespace gs::app {

// The whole log is read and validated before anything runs; its samples map through the
// scenario's falcon block, the log's time being the glass's; the run is paced to time_scale
// simulated seconds per wall second. The scenario's heat passes burn as bench torches; its tools
// are unused.
ToolDriver replay_driver(const Scenario& scenario, const std::string& log_path, double time_scale) {
  auto replay = std::make_shared<const falcon::FalconDriver>(falcon::read_falcon_log(log_path),
                                                             scenario.falcon);
  auto clock = std::make_shared<falcon::GlassClock>(time_scale);
  ToolDriver driver;
  driver.time_scale = time_scale;
  driver.start = [clock](double t) { clock->start(t); };
  driver.commands = [replay, clock, &scenario](double t) {
    clock->pace(t);
    return falcon::with_bench_torches(replay->at(t), scenario.heat_passes, t);
  };
  return driver;
}

void add_replay_command(CLI::App& cli, Command& chosen, const std::string& command_line) {
  auto args = std::make_shared<DrivenRunArgs>();
  auto log = std::make_shared<std::string>();
  CLI::App* replay = cli.add_subcommand(
      "replay", "Run a scenario with a recorded Falcon session driving the tools");
  replay->add_option("log", *log, "Falcon log (CSV, docs/falcon-log.md)")
      ->type_name("LOG.csv")
      ->required();
  add_driven_run_options(replay, *args);
  replay->callback([args, log, &chosen, command_line] {
    choose_driven_run(chosen, args, command_line, "replay",
                      [log](const Scenario& scenario, double time_scale) {
                        return replay_driver(scenario, *log, time_scale);
                      });
  });
}

}  // namespace gs::app

// What `replay` and `live` share: a scenario whose tools a Falcon drives, run like `run` with
// --scenario, --out, --backend, --gl, --steps, --set and --quiet.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/run_loop.h"

namespace gs::app {

struct DrivenRunArgs {
  std::string scenario, out, backend, gl;
  long long steps = -1;  // -1: the scenario's solver.steps
  std::vector<std::string> sets;
  bool quiet = false;
};

// Adds --scenario (required), --out, --backend, --gl, --steps, --set and --quiet to `command`,
// filling `args`.
void add_driven_run_options(CLI::App* command, DrivenRunArgs& args);

// Once parsing succeeded: loads the scenario (with its --set overrides), measures how fast its
// backend simulates it (a short bench run), picks real time or a slow motion from that
// (falcon::choose_time_scale), says which on stderr, makes the driver for that time scale and runs
// it as `run` does.
void choose_driven_run(Command& chosen, std::shared_ptr<const DrivenRunArgs> args,
                       const std::string& command_line, const std::string& command_name,
                       std::function<ToolDriver(const Scenario&, double time_scale)> make_driver);

}  // namespace gs::app

// Each subcommand registers its options on the CLI and returns what to run once parsing succeeded.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace gs::app {

using Command = std::function<int()>;  // returns the exit code; throws InputError / RunError

// `command_line` is the whole invocation, recorded in run reports.
void add_run_commands(CLI::App& cli, Command& chosen, const std::string& command_line);
void add_replay_command(CLI::App& cli, Command& chosen, const std::string& command_line);
void add_live_command(CLI::App& cli, Command& chosen, const std::string& command_line);
void add_info_command(CLI::App& cli, Command& chosen);
void add_bench_command(CLI::App& cli, Command& chosen);
void add_render_command(CLI::App& cli, Command& chosen);
void add_compare_command(CLI::App& cli, Command& chosen);
void add_sweep_command(CLI::App& cli, Command& chosen, const std::string& command_line);

}  // namespace gs::app

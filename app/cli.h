// The whole command line of glasssim: the executable parses it, and the bash completion and man
// pages are generated from it (app/bash_completion.h, tools/make-man-pages).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "app/commands.h"

namespace gs::app {

// Defines every subcommand and option on `cli`; `chosen` is what the parsed command runs.
// `command_line` is the whole invocation, recorded in run reports.
void define_cli(CLI::App& cli, Command& chosen, const std::string& command_line);

}  // namespace gs::app

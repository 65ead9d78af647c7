// "Did you mean": the answer to a mistyped subcommand, which CLI11 alone meets with "A subcommand
// is required" or a list of unexpected arguments.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace gs::app {

// When `word` is not one of `cli`'s subcommands: the message naming it, the nearest subcommand
// (schema::closest_word, as for scenario keys) and every subcommand. "" when `word` is a
// subcommand or an option.
std::string unknown_subcommand_message(CLI::App& cli, const std::string& word);

}  // namespace gs::app

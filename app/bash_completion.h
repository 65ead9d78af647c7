// Bash completion for glasssim, written from the CLI11 definition (app/cli.h) so that it offers
// exactly the subcommands and options the parser takes. Option values complete by what the
// option takes: the words of a CLI::IsMember check, files by the extension of the type name
// ("SCENARIO.yaml", "DUMP.h5"), any file ("FILE"), directories ("DIR"), scenario keys
// ("KEY=VALUE", from the schema table); other values (numbers, lists) get no completion.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace gs::app {

// The script: a function _glasssim registered with `complete -F _glasssim glasssim`. Throws
// std::logic_error, naming the option, for one whose values it cannot tell (a TEXT type without
// type_name or IsMember check) and for a top-level option taking a value.
std::string bash_completion(CLI::App& cli);

}  // namespace gs::app

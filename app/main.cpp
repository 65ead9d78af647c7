// glasssim: a headless batch simulator of lampworking. Exit codes: 0 success, 1 failure at run
// time, 2 bad input (command line, scenario, log, dump), 128 + signal for a run interrupted by
// SIGINT or SIGTERM (app/interrupt.h).
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli.h"
#include "app/cli_suggest.h"
#include "app/openmp_wait.h"
#include "core/error.h"

int main(int argc, char** argv) {
  gs::app::ensure_openmp_wait_policy(argv);
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App cli;
  gs::app::Command chosen;
  gs::app::define_cli(cli, chosen, command_line);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const std::string unknown = argc > 1 ? gs::app::unknown_subcommand_message(cli, argv[1]) : "";
    if (!unknown.empty() && e.get_exit_code() != 0) {
      std::fprintf(stderr, "glasssim: %s\n", unknown.c_str());
      return 2;
    }
    // CLI11 answers an unknown first option with "A subcommand is required"; name the option.
    if (argc > 1 && argv[1][0] == '-' && cli.get_subcommands().empty() && e.get_exit_code() != 0) {
      std::fprintf(stderr,
                   "glasssim: unknown option '%.60s' (allowed: --help, --version, or a subcommand "
                   "first; see glasssim --help)\n",
                   argv[1]);
      return 2;
    }
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return chosen();
  } catch (const gs::InputError& e) {
    std::fprintf(stderr, "glasssim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glasssim: error: %s\n", e.what());
    return 1;
  }
}

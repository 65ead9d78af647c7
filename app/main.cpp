// glasssim: a headless batch simulator of lampworking. Exit codes: 0 success, 1 failure at run
// time, 2 bad input (command line, scenario, log, dump), 128 + signal for a run interrupted by
// SIGINT or SIGTERM (app/interrupt.h).
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli_suggest.h"
#include "app/commands.h"
#include "app/openmp_wait.h"
#include "app/version.h"
#include "core/error.h"

int main(int argc, char** argv) {
  gs::app::ensure_openmp_wait_policy(argv);
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App cli{
      "glasssim: hot glass, heated by a burner and pulled with tweezers, simulated by SPH "
      "and rendered by volume ray-marching.\n"
      "Exit codes: 0 success, 1 failure at run time, 2 bad input, 130 / 143 interrupted (SIGINT / "
      "SIGTERM: the last state dumped, --resume continues)."};
  cli.set_version_flag("--version", std::string("glasssim ") + gs::app::kVersion);
  cli.require_subcommand(1);
  cli.footer(
      "Environment:\n"
      "  GLASSSIM_GL      egl | osmesa: the GL context where --gl and render.gl are auto\n"
      "  OMP_NUM_THREADS  CPU backend threads where solver.threads is 0 (default: all cores)\n"
      "  OMP_WAIT_POLICY  OpenMP barrier wait; glasssim sets passive unless it is set");
  gs::app::Command chosen;
  gs::app::add_run_commands(cli, chosen, command_line);
  gs::app::add_replay_command(cli, chosen, command_line);
  gs::app::add_live_command(cli, chosen, command_line);
  gs::app::add_render_command(cli, chosen);
  gs::app::add_sweep_command(cli, chosen, command_line);
  gs::app::add_compare_command(cli, chosen);
  gs::app::add_bench_command(cli, chosen);
  gs::app::add_info_command(cli, chosen);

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

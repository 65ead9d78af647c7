#include "app/cli.h"

#include "app/version.h"

namespace gs::app {

void define_cli(CLI::App& cli, Command& chosen, const std::string& command_line) {
  cli.name("glasssim");  // usage lines say glasssim, not the path it was started by
  cli.description(
      "glasssim: hot glass, heated by a burner and pulled with tweezers, simulated by SPH "
      "and rendered by volume ray-marching.\n"
      "Exit codes: 0 success, 1 failure at run time, 2 bad input, 130 / 143 interrupted (SIGINT / "
      "SIGTERM: the last state dumped, --resume continues).");
  cli.set_version_flag("--version", std::string("glasssim ") + kVersion);
  cli.require_subcommand(1);
  cli.footer(
      "Environment:\n"
      "  GLASSSIM_GL      egl | osmesa: the GL context where --gl and render.gl are auto\n"
      "  OMP_NUM_THREADS  CPU backend threads where solver.threads is 0 (default: all cores)\n"
      "  OMP_WAIT_POLICY  OpenMP barrier wait (unset: passive, GOMP_SPINCOUNT 3000)");
  add_run_commands(cli, chosen, command_line);
  add_replay_command(cli, chosen, command_line);
  add_live_command(cli, chosen, command_line);
  add_render_command(cli, chosen);
  add_sweep_command(cli, chosen, command_line);
  add_compare_command(cli, chosen);
  add_bench_command(cli, chosen);
  add_info_command(cli, chosen);
}

}  // namespace gs::app

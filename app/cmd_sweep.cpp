// `glasssim sweep SWEEP.yaml`: a scenario over a grid of overrides (docs/sweep.md). The sweep
// library plans, dispatches and tabulates; each case is an in-process `run` into its folder.
#include <memory>

#include "app/commands.h"
#include "app/run_loop.h"
#include "backends/backends.h"
#include "sweep/sweep_run.h"

namespace gs::app {
namespace {

struct SweepArgs {
  std::string file, out;
  bool quiet = false;
};

}  // namespace

void add_sweep_command(CLI::App& cli, Command& chosen, const std::string& command_line) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sweep = cli.add_subcommand(
      "sweep", "Run a scenario over a grid of --set overrides; gather a CSV and Markdown table");
  sweep->add_option("sweep", args->file, "Sweep YAML file (docs/sweep.md)")
      ->required()
      ->type_name("SWEEP.yaml");
  sweep->add_option("--out", args->out, "Folder of the cases and tables (default: the file's out:)")
      ->type_name("DIR");
  sweep->add_flag("--quiet", args->quiet, "No line per case on stderr");
  sweep->footer(
      "Finished cases (report.json with status completed) are not run again. Under mpirun (a "
      "build with GLASSSIM_MPI) rank 0 hands the cases out to every rank.");
  sweep->callback([args, &chosen, command_line] {
    chosen = [args, command_line] {
      sweep::SweepSpec spec = sweep::load_sweep(args->file);
      if (!args->out.empty()) spec.out = args->out;
      const sweep::SweepPlan plan = sweep::plan_sweep(spec);
      sweep::SweepOptions options;
      options.quiet = args->quiet;
      options.start_worker = use_cuda_device_of_rank;
      return sweep::run_sweep(
          plan,
          [command_line](const sweep::SweepCase& c, const std::string& dir) {
            RunOptions run;
            run.out_dir = dir;
            run.quiet = true;
            run.command_line = command_line + " (case " + c.id + ")";
            return run_scenario(c.scenario, scripted_driver(c.scenario), run);
          },
          options);
    };
  });
}

}  // namespace gs::app

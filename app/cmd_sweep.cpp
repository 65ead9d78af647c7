// `glasssim sweep SWEEP.yaml`: a scenario over a grid of overrides (docs/sweep.md), and `glasssim
// tradeoff SWEEP.yaml`: the same sweep read as error against wall time with the Pareto front. The
// sweep library plans, dispatches and tabulates; each case is an in-process `run` into its folder.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/commands.h"
#include "app/run_loop.h"
#include "backends/backends.h"
#include "core/error.h"
#include "sweep/sweep_run.h"
#include "sweep/tradeoff.h"

namespace gs::app {
namespace {

struct SweepArgs {
  std::string file, out;
  bool quiet = false;
  std::string error = "hausdorff_m";  // tradeoff: the column read as the error
};

int run_sweep_command(const SweepArgs& args, const std::string& command_line, bool tradeoff) {
  sweep::SweepSpec spec = sweep::load_sweep(args.file);
  if (!args.out.empty()) spec.out = args.out;
  const sweep::SweepPlan plan = sweep::plan_sweep(spec);
  if (tradeoff && plan.reference < 0)
    throw InputError(spec.path +
                     ": tradeoff needs a reference case (reference: {key: value, ...}, "
                     "docs/sweep.md)");
  sweep::SweepOptions options;
  options.quiet = args.quiet;
  options.start_worker = use_cuda_device_of_rank;
  if (tradeoff)
    options.after_tables = [&](const sweep::SweepTables& tables) {
      sweep::write_tradeoff(plan, tables, args.error);
      if (!args.quiet)
        std::fprintf(stderr, "glasssim tradeoff: %s, %s (plot: tools/plot-tradeoff %s)\n",
                     (std::filesystem::path(plan.spec.out) / "tradeoff.csv").c_str(),
                     (std::filesystem::path(plan.spec.out) / "tradeoff.md").c_str(),
                     (std::filesystem::path(plan.spec.out) / "tradeoff.csv").c_str());
    };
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
}

void add_sweep_like(CLI::App& cli, Command& chosen, const std::string& command_line,
                    const char* name, const char* description, const char* footer, bool tradeoff) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub = cli.add_subcommand(name, description);
  sub->add_option("sweep", args->file, "Sweep YAML file (docs/sweep.md)")
      ->required()
      ->type_name("SWEEP.yaml");
  sub->add_option("--out", args->out, "Folder of the cases and tables (default: the file's out:)")
      ->type_name("DIR");
  sub->add_flag("--quiet", args->quiet, "No line per case on stderr");
  if (tradeoff)
    sub->add_option("--error", args->error,
                    "The metric against the reference read as the error (its absolute value)")
        ->check(CLI::IsMember(sweep::tradeoff_error_columns()))
        ->capture_default_str();
  // Its own lines before the environment that every subcommand inherits from glasssim's footer.
  sub->footer(std::string(footer) + "\n\n" + sub->get_footer());
  sub->callback([args, &chosen, command_line, tradeoff] {
    chosen = [args, command_line, tradeoff] {
      return run_sweep_command(*args, command_line, tradeoff);
    };
  });
}

}  // namespace

void add_sweep_command(CLI::App& cli, Command& chosen, const std::string& command_line) {
  add_sweep_like(cli, chosen, command_line, "sweep",
                 "Run a scenario over a grid of --set overrides; gather a CSV and Markdown table",
                 "Finished cases (report.json with status completed) are not run again. Under "
                 "mpirun (a build with GLASSSIM_MPI) rank 0 hands the cases out to every rank.",
                 false);
  add_sweep_like(cli, chosen, command_line, "tradeoff",
                 "Run a sweep with a reference case; tabulate error against wall time and the "
                 "Pareto front",
                 "Writes sweep.csv and sweep.md, then tradeoff.csv and tradeoff.md: each case's "
                 "wall time, error and whether it is on the front. tools/plot-tradeoff draws the "
                 "CSV.",
                 true);
}

}  // namespace gs::app

// `glasssim sweep SWEEP.yaml`: a scenario over a grid of overrides (docs/sweep.md), and `glasssim
// tradeoff SWEEP.yaml`: the same sweep read as error against wall time with the Pareto front. The
// sweep library plans, dispatches and tabulates; each case is a `run` into its folder: in this
// process with one job, in a child `glasssim sweep ... --run-case ID` with several.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "app/case_process.h"
#include "app/commands.h"
#include "app/interrupt.h"
#include "app/run_loop.h"
#include "backends/backends.h"
#include "core/error.h"
#include "sweep/case_folder.h"
#include "sweep/sweep_run.h"
#include "sweep/tradeoff.h"

namespace gs::app {
namespace {

struct SweepArgs {
  std::string file, out;
  bool quiet = false;
  int jobs = 0;                       // 0: the sweep file's jobs:
  std::string error = "hausdorff_m";  // tradeoff: the column read as the error
  std::string run_case;               // internal: run only this case, in this process
  int device_rank = -1;               // internal: the parent's rank on its node (its GPU)
};

int run_case_here(const sweep::SweepCase& c, const std::string& dir,
                  const std::string& command_line) {
  RunOptions run;
  run.out_dir = dir;
  run.quiet = true;
  run.command_line = command_line + " (case " + c.id + ")";
  return run_scenario(c.scenario, scripted_driver(c.scenario), run);
}

// A child's side of --jobs: one case, into the folder its parent prepared; an error goes to the
// folder's failure.txt as the parent would have written it.
int run_one_case(const sweep::SweepPlan& plan, const SweepArgs& args,
                 const std::string& command_line) {
  for (const sweep::SweepCase& c : plan.cases) {
    if (c.id != args.run_case) continue;
    try {
      if (args.device_rank >= 0) use_cuda_device_of_rank(args.device_rank);
      return run_case_here(c, sweep::case_dir(plan, c), command_line);
    } catch (const std::exception& e) {
      sweep::record_failure(plan, c, std::string("failed: ") + e.what());
      throw;
    }
  }
  throw InputError(plan.spec.path + ": no case '" + args.run_case + "' in this sweep");
}

// The parent's side of --jobs: each case in a child process; each child gets an equal share of
// the cores as OpenMP threads unless OMP_NUM_THREADS says otherwise.
sweep::CaseRunner child_runner(const sweep::SweepPlan& plan, int jobs,
                               const std::atomic<int>& local_rank,
                               const InterruptGuard& interrupt) {
  const std::string self = own_executable();
  std::vector<std::pair<std::string, std::string>> env;
  if (!std::getenv("OMP_NUM_THREADS"))
    env.emplace_back(
        "OMP_NUM_THREADS",
        std::to_string(std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / jobs)));
  return
      [self, env, &plan, &local_rank, &interrupt](const sweep::SweepCase& c, const std::string&) {
        const std::vector<std::string> argv = {
            self,    "sweep",         plan.spec.path,
            "--out", plan.spec.out,   "--run-case",
            c.id,    "--device-rank", std::to_string(local_rank.load())};
        if (interrupt.signal() != 0)
          return 128 + interrupt.signal();  // start no case once asked to stop
        const int code = run_child_process(argv, env, [&interrupt] { return interrupt.signal(); });
        // A child that a signal of its own ended (a crash, the OOM killer) could not say why.
        if (code >= 128 && interrupt.signal() == 0 && sweep::recorded_failure(plan, c).empty())
          throw RunError("the case's process ended by signal " + std::to_string(code - 128));
        return code;
      };
}

int run_sweep_command(const SweepArgs& args, const std::string& command_line, bool tradeoff) {
  sweep::SweepSpec spec = sweep::load_sweep(args.file);
  if (!args.out.empty()) spec.out = args.out;
  const sweep::SweepPlan plan = sweep::plan_sweep(spec);
  if (!args.run_case.empty()) return run_one_case(plan, args, command_line);
  const int jobs = args.jobs > 0 ? args.jobs : spec.jobs;
  if (tradeoff && plan.reference < 0)
    throw InputError(spec.path +
                     ": tradeoff needs a reference case (reference: {key: value, ...}, "
                     "docs/sweep.md)");
  sweep::SweepOptions options;
  options.quiet = args.quiet;
  options.jobs = jobs;
  std::atomic<int> local_rank{0};
  // With several jobs the children take the GPU; this process only passes its rank on.
  options.start_worker = jobs > 1 ? sweep::StartWorker([&local_rank](int r) { local_rank = r; })
                                  : sweep::StartWorker(use_cuda_device_of_rank);
  if (tradeoff)
    options.after_tables = [&](const sweep::SweepTables& tables) {
      sweep::write_tradeoff(plan, tables, args.error);
      if (!args.quiet)
        std::fprintf(stderr, "glasssim tradeoff: %s, %s (plot: tools/plot-tradeoff %s)\n",
                     (std::filesystem::path(plan.spec.out) / "tradeoff.csv").c_str(),
                     (std::filesystem::path(plan.spec.out) / "tradeoff.md").c_str(),
                     (std::filesystem::path(plan.spec.out) / "tradeoff.csv").c_str());
    };
  if (jobs <= 1)
    return sweep::run_sweep(
        plan,
        [command_line](const sweep::SweepCase& c, const std::string& dir) {
          return run_case_here(c, dir, command_line);
        },
        options);
  const InterruptGuard interrupt;  // forwarded to the running children, once
  return sweep::run_sweep(plan, child_runner(plan, jobs, local_rank, interrupt), options);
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
  sub->add_option("--jobs", args->jobs,
                  "Cases at a time, each in a process of its own (each MPI rank; default: the "
                  "file's jobs:, else 1)")
      ->check(CLI::Range(1, sweep::kMaxJobs))
      ->type_name("UINT");
  // A parent sweep's call of itself for one case (--jobs); not for people.
  sub->add_option("--run-case", args->run_case)->group("");
  sub->add_option("--device-rank", args->device_rank)->group("");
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

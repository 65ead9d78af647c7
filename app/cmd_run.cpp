// `glasssim run` and `glasssim validate`.
#include <cstdio>
#include <memory>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/run_loop.h"
#include "core/initial_state.h"
#include "io/scenario_checks.h"
#include "io/scenario_yaml.h"

namespace gs::app {
namespace {

constexpr long long kMaxSteps = 1'000'000'000'000;  // solver.steps' range (0..1e12)

struct RunArgs {
  std::string scenario, out, backend, gl, resume;
  long long steps = -1;
  std::vector<std::string> sets;
  bool quiet = false;
};

// --backend and --steps are --set overrides with their own flags.
std::vector<std::string> overrides_of(const RunArgs& a) {
  std::vector<std::string> all = a.sets;
  if (!a.backend.empty()) all.push_back("solver.backend=" + a.backend);
  if (!a.gl.empty()) all.push_back("render.gl=" + a.gl);
  if (a.steps >= 0) all.push_back("solver.steps=" + std::to_string(a.steps));
  return all;
}

}  // namespace

void add_run_commands(CLI::App& cli, Command& chosen, const std::string& command_line) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = cli.add_subcommand("run", "Run a scenario: HDF5 dump, PNG frames, run report");
  run->add_option("scenario", args->scenario, "Scenario YAML file")
      ->type_name("SCENARIO.yaml")
      ->required();
  run->add_option("--out", args->out,
                  "Output directory (default: the scenario's outputs.directory)")
      ->type_name("DIR");
  run->add_option("--backend", args->backend, "Simulation backend (default: solver.backend)")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  run->add_option("--gl", args->gl, "GL context for frames (default: render.gl)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
  run->add_option("--steps", args->steps,
                  "Length of the whole run in steps (a --resume with the same N ends at step N)")
      ->check(whole_number(kMaxSteps));
  run->add_option("--set", args->sets, "Override a scenario field: key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  run->add_option("--resume", args->resume, "Continue from the last frame of this HDF5 dump")
      ->type_name("DUMP.h5")
      ->check(CLI::ExistingFile);
  run->add_flag("--quiet", args->quiet, "No progress on stderr");
  run->callback([args, &chosen, command_line] {
    chosen = [args, command_line] {
      const Scenario scenario = load_scenario(args->scenario, overrides_of(*args));
      RunOptions options;
      options.out_dir = args->out;
      options.resume_dump = args->resume;
      options.quiet = args->quiet;
      options.command_line = command_line;
      return run_scenario(scenario, scripted_driver(scenario), options);
    };
  });

  auto vargs = std::make_shared<RunArgs>();
  CLI::App* validate = cli.add_subcommand(
      "validate", "Check a scenario completely (schema, ranges, stability limits); writes nothing");
  validate->add_option("scenario", vargs->scenario, "Scenario YAML file")
      ->type_name("SCENARIO.yaml")
      ->required();
  validate->add_option("--set", vargs->sets, "Override a scenario field: key.path=value")
      ->type_name("KEY=VALUE");
  validate->callback([vargs, &chosen] {
    chosen = [vargs] {
      const Scenario s = load_scenario(vargs->scenario, vargs->sets);
      check_setup_located(s);
      if (s.solver.dt_auto && s.solver.end_time > 0)
        std::printf("%s: ok (%lld particles, to t = %g s with dt auto in %g..%g s)\n",
                    vargs->scenario.c_str(), particle_count(s), s.solver.end_time, s.solver.dt_min,
                    s.solver.dt_max);
      else if (s.solver.dt_auto)
        std::printf("%s: ok (%lld particles, %lld steps of dt auto in %g..%g s)\n",
                    vargs->scenario.c_str(), particle_count(s), s.solver.steps, s.solver.dt_min,
                    s.solver.dt_max);
      else
        std::printf("%s: ok (%lld particles, %lld steps of %g s)\n", vargs->scenario.c_str(),
                    particle_count(s), s.solver.steps, s.solver.dt);
      return 0;
    };
  });
}

}  // namespace gs::app

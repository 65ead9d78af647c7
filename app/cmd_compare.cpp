// `glasssim compare A.h5 B.h5`: the error metrics between two runs (docs/accuracy.md).
#include <cstdio>
#include <memory>

#include "analysis/run_comparison.h"
#include "app/cli_checks.h"
#include "app/commands.h"

namespace gs::app {
namespace {

struct CompareArgs {
  std::string a, b;
  double time = -1;
  long long frame = -1;
  bool json = false;
};

}  // namespace

void add_compare_command(CLI::App& cli, Command& chosen) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* compare = cli.add_subcommand(
      "compare", "Error metrics between two runs' dumps: shape, temperature, events, frames");
  compare->add_option("a", args->a, "First run's HDF5 dump")
      ->required()
      ->check(CLI::ExistingFile)
      ->type_name("DUMP.h5");
  compare->add_option("b", args->b, "Second run's HDF5 dump")
      ->required()
      ->check(CLI::ExistingFile)
      ->type_name("DUMP.h5");
  CLI::Option* time =
      compare->add_option("--time", args->time, "Compare each dump's frame nearest this time [s]")
          ->check(CLI::NonNegativeNumber);
  compare->add_option("--frame", args->frame, "Compare this frame index of both dumps")
      ->check(whole_number(1'000'000'000))
      ->excludes(time);
  compare->add_flag("--json", args->json, "Print the metrics as JSON");
  // Its own lines before the environment that every subcommand inherits from glasssim's footer.
  compare->footer("Default: the last frame of each dump. Formulas: docs/accuracy.md.\n\n" +
                  compare->get_footer());
  compare->callback([args, &chosen] {
    chosen = [args] {
      analysis::FrameChoice choice;
      if (args->time >= 0) {
        choice.kind = analysis::FrameChoice::Kind::kTime;
        choice.time = args->time;
      } else if (args->frame >= 0) {
        choice.kind = analysis::FrameChoice::Kind::kIndex;
        choice.index = static_cast<int>(args->frame);
      }
      const analysis::Comparison c = analysis::compare_runs(args->a, args->b, choice);
      const std::string text = args->json ? comparison_json(c) : comparison_text(c);
      std::fputs(text.c_str(), stdout);
      return 0;
    };
  });
}

}  // namespace gs::app

// The completion generator refuses, naming the option, what it cannot complete; what it writes
// for the real command line is tested by sourcing the installed script (tests/app/install_test.py).
#include <gtest/gtest.h>

#include <stdexcept>

#include "app/bash_completion.h"

namespace gs::app {
namespace {

std::string thrown_by(CLI::App& cli) {
  try {
    bash_completion(cli);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(BashCompletion, AnOptionThatDoesNotSayWhatItTakesIsRefused) {
  CLI::App cli;
  std::string text;
  cli.add_subcommand("run")->add_option("--output", text, "where to write");
  EXPECT_NE(thrown_by(cli).find("glasssim run --output takes 'TEXT'"), std::string::npos)
      << thrown_by(cli);
}

TEST(BashCompletion, SeveralPositionalsAndTopLevelValuesAreRefused) {
  CLI::App two;
  std::string a, b;
  CLI::App* sub = two.add_subcommand("compare");
  sub->add_option("first", a)->type_name("DUMP.h5");
  sub->add_option("second", b)->type_name("DUMP.h5");
  EXPECT_NE(thrown_by(two).find("glasssim compare has several positionals"), std::string::npos);

  CLI::App top;
  top.add_option("--config", a)->type_name("FILE");
  EXPECT_NE(thrown_by(top).find("top-level option --config takes a value"), std::string::npos);
}

TEST(BashCompletion, ValuesCompleteByWhatTheOptionTakes) {
  CLI::App cli;
  std::string text;
  int count = 0;
  CLI::App* sub = cli.add_subcommand("go");
  sub->add_option("scene", text)->type_name("SCENE.yaml");
  sub->add_option("--mode", text)->check(CLI::IsMember({"fast", "slow"}));
  sub->add_option("--count", count);
  sub->add_option("--into", text)->type_name("DIR");
  const std::string script = bash_completion(cli);
  EXPECT_NE(script.find("--mode) COMPREPLY=($(compgen -W \"fast slow\" -- \"$cur\")); return ;;"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("--count) :; return ;;"), std::string::npos) << script;
  EXPECT_NE(script.find("--into) _glasssim_dirs; return ;;"), std::string::npos) << script;
  EXPECT_NE(script.find("        _glasssim_files yaml\n"), std::string::npos) << script;
  EXPECT_NE(script.find("compgen -W \"-h --help --mode --count --into\""), std::string::npos)
      << script;
}

}  // namespace
}  // namespace gs::app

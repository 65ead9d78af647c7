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

TEST(BashCompletion, ATopLevelOptionTakingAValueIsRefused) {
  CLI::App top;
  std::string file;
  top.add_option("--config", file)->type_name("FILE");
  EXPECT_NE(thrown_by(top).find("top-level option --config takes a value"), std::string::npos);
}

TEST(BashCompletion, PositionalsCompleteByPosition) {
  CLI::App cli;
  std::string a, log;
  std::vector<std::string> rest;
  CLI::App* sub = cli.add_subcommand("compare");
  sub->add_option("first", a)->type_name("DUMP.h5");
  sub->add_option("--log", log)->type_name("LOG.csv");
  sub->add_option("more", rest)->type_name("SCENE.yaml");
  const std::string script = bash_completion(cli);
  EXPECT_NE(script.find("case $(_glasssim_positionals $((i + 1)) \"--log\") in\n"
                        "        0) _glasssim_files h5 ;;\n"
                        "        1) _glasssim_files yaml ;;\n"
                        "        *) _glasssim_files yaml ;;\n"),
            std::string::npos)
      << script;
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
  EXPECT_NE(script.find("        0) _glasssim_files yaml ;;\n"
                        "        *) COMPREPLY=($(compgen -W \"-h --help --mode --count --into\""),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("compgen -W \"-h --help --mode --count --into\""), std::string::npos)
      << script;
}

}  // namespace
}  // namespace gs::app

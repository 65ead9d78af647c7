// Writes glasssim's bash completion (app/bash_completion.h) to the file named by its argument; run
// at build time, and installed as share/bash-completion/completions/glasssim.
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

#include "app/bash_completion.h"
#include "app/cli.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT\n", argv[0]);
    return 2;
  }
  try {
    CLI::App cli;
    gs::app::Command chosen;
    gs::app::define_cli(cli, chosen, "");
    const std::string script = gs::app::bash_completion(cli);  // nothing written when it throws
    std::ofstream(argv[1], std::ios::binary) << script;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}

// libFuzzer harness: the scenario loader with --set overrides (issue 17). The input is YAML text,
// then, after each NUL byte, one override "key.path=value". Bad input must be an InputError; a
// crash, leak, hang or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/scenario_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> pieces;
  std::size_t start = 0;
  while (true) {
    const std::size_t nul = input.find('\0', start);
    pieces.push_back(input.substr(start, nul - start));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  const std::vector<std::string> overrides(pieces.begin() + 1, pieces.end());
  try {
    // As if in scenarios/, so that the seeds' `base: presets/thesis.yaml` resolves.
    gs::load_scenario_text(pieces.front(), GS_SOURCE_DIR "/scenarios/fuzz.yaml", overrides);
  } catch (const gs::InputError&) {
  }
  return 0;
}

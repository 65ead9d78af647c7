// libFuzzer harness: the Falcon log reader (issue 17). Bad input must be an InputError; a crash,
// leak, hang or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/falcon/falcon_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    gs::falcon::parse_falcon_log(std::string(reinterpret_cast<const char*>(data), size),
                                 "fuzz.csv");
  } catch (const gs::InputError&) {
  }
  return 0;
}

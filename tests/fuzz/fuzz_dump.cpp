// libFuzzer harness: the dump reader (issue 17) on a file with any bytes, the way `render` and
// `--resume` read it: checked in a child process first (io/dump_checks.h), then read here. Bad
// input must be an InputError; a crash, leak, hang or any other exception in this process is a
// finding.
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "io/dump_checks.h"
#include "io/dump_hdf5.h"

// A libhdf5 crash in check_dump_in_child's child is the outcome the app expects, not a finding:
// the child then exits as any crashed reader would, instead of running libFuzzer's crash report.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pthread_atfork(nullptr, nullptr, [] { __sanitizer_set_death_callback([] { ::_exit(70); }); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/glasssim-fuzz-dump-" + std::to_string(::getpid()) + ".h5";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return 0;
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  try {
    // libhdf5 itself crashes on some damaged files (the first within a few inputs) and loops on
    // others: only what the child could read within 1 s is read in this process.
    gs::check_dump_in_child(path, 1);
    const gs::DumpContents info = gs::read_dump_info(path);
    for (int frame = 0; frame < std::min(info.frames, 4); ++frame)
      gs::restart_problem(gs::read_dump_frame(path, frame));
  } catch (const gs::InputError&) {
  }
  return 0;
}

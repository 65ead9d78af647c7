// libFuzzer harness: the dump reader (issue 17) on a file with any bytes, read the way `render` and
// `--resume` read it. libhdf5 itself crashes on some damaged files and loops on others, so the app
// reads a dump in a forked child first (check_dump_in_child) and only then in its own process; here
// a long-lived reader process plays the child's part. Every input it survives is read here too, and
// must then give a dump or an InputError: a crash, leak, hang or other exception is a finding.
//
// Why not check_dump_in_child itself: a fork of this ASan process per input cost most of the
// harness's time (page tables of some 60 MB, then copy-on-write faults), about 100 inputs a second.
// The reader process is replaced when it crashes or hangs, and every 1000 inputs so that what
// libhdf5 leaks on damaged files stays bounded. A hang is told by CPU time (SIGPROF after 100 ms
// of it), not by the clock: about one input in ten makes libhdf5 loop, and a limit of 1 s by the
// clock cost half the harness's time on an idle machine, while on a busy one a sound read can
// take a second by the clock. Its coverage does not reach libFuzzer (it is
// another process): the read in this process is what guides the mutations.
#include <poll.h>
#include <sanitizer/common_interface_defs.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <utility>

#include "core/error.h"
#include "io/dump_checks.h"
#include "io/dump_hdf5.h"

namespace {

// A sound small dump reads in about 5 ms of CPU time. The clock's limit only catches a reader
// that blocks without using CPU time; it stays below libFuzzer's -timeout of 10 s.
constexpr long kReadCpuLimitUs = 100'000;
constexpr int kReadWallLimitMs = 5000;
constexpr int kInputsPerReader = 1000;

void read_dump(const std::string& path) {
  const gs::DumpReader dump(path);
  for (int frame = 0; frame < std::min(dump.contents().frames, 4); ++frame)
    gs::restart_problem(dump.frame(frame));
}

// The reader process: reads `path` for each byte it is sent, answers one byte when done.
[[noreturn]] void serve(int requests, int replies, const std::string& path) {
  // A crash in libhdf5 is what this process is for, not a finding: die of the signal, without the
  // sanitizer's report (symbolizing one costs a second, and most inputs that crash it crash it
  // this way); a sanitizer report (libhdf5's memcpy of overlapping buffers, say) exits as a crashed
  // reader would, instead of running libFuzzer's crash report.
  for (const int number : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(number, SIG_DFL);
  __sanitizer_set_death_callback([] { ::_exit(70); });
  char request = 0;
  while (::read(requests, &request, 1) == 1) {
    // SIGPROF's default action ends the process: a hang becomes a reader that died.
    itimerval limit{};
    limit.it_value.tv_usec = kReadCpuLimitUs;
    ::setitimer(ITIMER_PROF, &limit, nullptr);
    try {
      read_dump(path);
    } catch (const std::exception&) {
    }
    const itimerval off{};
    ::setitimer(ITIMER_PROF, &off, nullptr);
    if (::write(replies, &request, 1) != 1) break;
  }
  ::_exit(0);
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  // Whether the reader process read `path` without crashing or hanging.
  bool survives() {
    if (pid_ < 0 || served_ == kInputsPerReader) restart();
    ++served_;
    const char request = 1;
    if (::write(requests_, &request, 1) != 1) return stop();
    pollfd reply{replies_, POLLIN, 0};
    int ready = 0;
    do {
      ready = ::poll(&reply, 1, kReadWallLimitMs);  // libFuzzer's -timeout alarm interrupts it
    } while (ready < 0 && errno == EINTR);
    char answer = 0;
    if (ready != 1 || ::read(replies_, &answer, 1) != 1) return stop();
    return true;
  }

 private:
  void restart() {
    stop();
    int to_reader[2], from_reader[2];
    if (::pipe(to_reader) != 0 || ::pipe(from_reader) != 0) std::abort();
    pid_ = ::fork();
    if (pid_ < 0) std::abort();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // no reader left looping when the fuzzer ends
      ::close(to_reader[1]);
      ::close(from_reader[0]);
      serve(to_reader[0], from_reader[1], path_);
    }
    ::close(to_reader[0]);
    ::close(from_reader[1]);
    requests_ = to_reader[1];
    replies_ = from_reader[0];
    served_ = 0;
  }

  // Ends the reader process (the next input starts another); returns false, for survives().
  bool stop() {
    if (pid_ < 0) return false;
    ::close(requests_);
    ::close(replies_);
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return false;
  }

  std::string path_;
  pid_t pid_ = -1;
  int requests_ = -1, replies_ = -1;
  int served_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::signal(SIGPIPE, SIG_IGN);  // a reader that died is seen as such, not as this process's end
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // tmpfs where there is one: libhdf5 reads a file in a few hundred small preads.
  static const std::string path =
      std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/glasssim-fuzz-dump-" +
      std::to_string(::getpid()) + ".h5";
  static Reader reader(path);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return 0;
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  // What dump_file_problem refuses never reaches libhdf5: no reader process needed.
  if (!gs::dump_file_problem(path).empty() || reader.survives()) {
    try {
      read_dump(path);
    } catch (const gs::InputError&) {
    }
  }
  return 0;
}

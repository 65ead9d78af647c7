// A crash of the CUDA tests on the GPU host prints where it happened: that host has no debugger,
// and device time is too scarce to reproduce a crash twice. The faulting instruction, the fault
// address and the words on top of the stack (after a call through a bad pointer the first is the
// caller's return address) come with the module each falls in; resolve "module+offset" where the
// bundle was built: `addr2line -Cfie build/tests/cuda/glasssim_cuda_tests 0xOFFSET`.
#include <dlfcn.h>
#include <execinfo.h>
#include <ucontext.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <initializer_list>

namespace {

void describe(const char* what, const void* address) {
  Dl_info info{};
  char line[512];
  if (dladdr(address, &info) && info.dli_fname) {
    const long offset = static_cast<const char*>(address) - static_cast<const char*>(info.dli_fbase);
    std::snprintf(line, sizeof line, "%s %p = %s+0x%lx (%s)\n", what, address, info.dli_fname,
                  offset, info.dli_sname ? info.dli_sname : "?");
  } else {
    std::snprintf(line, sizeof line, "%s %p (in no module)\n", what, address);
  }
  (void)!write(STDERR_FILENO, line, __builtin_strlen(line));
}

void print_crash_and_die(int signal_number, siginfo_t* info, void* context) {
  const auto* uc = static_cast<const ucontext_t*>(context);
  char line[128];
  std::snprintf(line, sizeof line, "\n*** fatal signal %d\n", signal_number);
  (void)!write(STDERR_FILENO, line, __builtin_strlen(line));
  describe("instruction", reinterpret_cast<void*>(uc->uc_mcontext.gregs[REG_RIP]));
  describe("fault address", info->si_addr);
  const auto* stack = reinterpret_cast<void* const*>(uc->uc_mcontext.gregs[REG_RSP]);
  for (int k = 0; k < 24; ++k) describe("stack word", stack[k]);
  void* frames[64];
  backtrace_symbols_fd(frames, backtrace(frames, 64), STDERR_FILENO);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

const bool installed = [] {
  void* warm[1];
  backtrace(warm, 1);  // loads libgcc now: it cannot be loaded safely inside the handler
  struct sigaction action{};
  action.sa_sigaction = print_crash_and_die;
  action.sa_flags = SA_SIGINFO;
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(s, &action, nullptr);
  return true;
}();

}  // namespace

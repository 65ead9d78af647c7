// Ctrl-C (SIGINT) and SIGTERM during a run: the first asks the run to stop after the step in
// progress, so it writes its last dump frame (a --resume continues from it) and a report with
// status "interrupted"; a second one ends the process at once, as it would have without glasssim.
#pragma once

#include <csignal>

namespace gs::app {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  int signal() const;  // the signal received (SIGINT, SIGTERM), 0 while none was

 private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

}  // namespace gs::app

#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace gs::app {

Progress::Progress(long long first_step, long long last_step, bool quiet)
    : first_(first_step),
      last_(last_step),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_print_(start_) {}

bool Progress::due(long long step) {
  if (quiet_ || last_ <= first_) return false;
  if (step == last_) return true;
  if (terminal_) return Clock::now() - last_print_ >= std::chrono::milliseconds(200);
  return 100 * (step - first_) / (last_ - first_) >= next_percent_;
}

void Progress::update(long long step, double sim_time, const StepStats& stats) {
  const auto now = Clock::now();
  const int percent = static_cast<int>(100 * (step - first_) / (last_ - first_));
  while (next_percent_ <= percent) next_percent_ += 10;
  last_print_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? (step - first_) / wall : 0;
  std::fprintf(stderr, "%sstep %lld/%lld  t=%.4g s  %.0f steps/s  T %.0f..%.0f degC  gripped %d%s",
               terminal_ ? "\r" : "", step, last_, sim_time, rate, stats.min_temperature,
               stats.max_temperature, stats.gripped, terminal_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::done() {
  if (terminal_ && printed_) std::fputc('\n', stderr);
}

}  // namespace gs::app

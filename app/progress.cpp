#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

namespace gs::app {

Progress::Progress(long long first_step, long long last_step, double first_time, double end_time,
                   bool quiet)
    : first_(first_step),
      last_(last_step),
      first_time_(first_time),
      end_time_(end_time),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_print_(start_) {}

int Progress::percent(long long step, double sim_time) const {
  if (end_time_ > 0)
    return static_cast<int>(100 * (sim_time - first_time_) / (end_time_ - first_time_));
  return static_cast<int>(100 * (step - first_) / (last_ - first_));
}

bool Progress::due(long long step, double sim_time) {
  if (quiet_ || last_ <= first_ || (end_time_ > 0 && end_time_ <= first_time_)) return false;
  if (step == last_ || (end_time_ > 0 && sim_time >= end_time_)) return true;
  if (terminal_) return Clock::now() - last_print_ >= std::chrono::milliseconds(200);
  return percent(step, sim_time) >= next_percent_;
}

void Progress::update(long long step, double sim_time, const StepStats& stats) {
  const auto now = Clock::now();
  const int done = percent(step, sim_time);
  while (next_percent_ <= done) next_percent_ += 10;
  last_print_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? (step - first_) / wall : 0;
  // Of how many steps, or until which time.
  char of[32] = "", until[32] = "";
  if (end_time_ > 0)
    std::snprintf(until, sizeof until, "/%.4g", end_time_);
  else
    std::snprintf(of, sizeof of, "/%lld", last_);
  std::fprintf(stderr, "%sstep %lld%s  t=%.4g%s s  %.0f steps/s  T %.0f..%.0f degC  gripped %d%s",
               terminal_ ? "\r" : "", step, of, sim_time, until, rate, stats.min_temperature,
               stats.max_temperature, stats.gripped, terminal_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::done() {
  if (terminal_ && printed_) std::fputc('\n', stderr);
}

}  // namespace gs::app

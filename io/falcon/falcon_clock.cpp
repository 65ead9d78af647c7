#include "io/falcon/falcon_clock.h"

#include <cmath>
#include <thread>

namespace gs::falcon {

double choose_time_scale(double capacity) {
  const double usable = kPaceHeadroom * capacity;
  if (usable >= 1) return 1;
  return 1 / std::ceil(1 / usable);
}

void GlassClock::start(double glass_seconds) {
  glass0_ = glass_seconds;
  wall0_ = Clock::now();
}

double GlassClock::pace(double glass_seconds) const {
  const double device = (glass_seconds - glass0_) / scale_;
  const Clock::time_point due =
      wall0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(device));
  // Sleeping costs a scheduler tick: wait only once the glass is a millisecond ahead, so a fast
  // backend runs in short bursts instead of sleeping every step.
  if (due - Clock::now() > std::chrono::milliseconds(1)) std::this_thread::sleep_until(due);
  return device;
}

}  // namespace gs::falcon

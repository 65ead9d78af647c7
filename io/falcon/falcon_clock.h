// Glass time against the wall clock for `replay` and `live`: the simulation keeps time_scale
// simulated seconds per wall second, 1 (real time) where the backend is fast enough, else a
// stated slow motion 1:N. A paced run waits whenever the glass gets ahead of the wall clock; live,
// the device's time is scaled by the same factor (glass time = time_scale x device time), so the
// hand's motion keeps its shape in the glass's time instead of being compressed by whatever the
// simulation's speed happens to be.
#pragma once

#include <chrono>

namespace gs::falcon {

// The share of the backend's measured speed a paced run asks for: writing outputs, drawing frames
// and the device's own thread take the rest.
inline constexpr double kPaceHeadroom = 0.75;

// Simulated seconds per wall second for a backend that simulates `capacity` of them: 1 when
// kPaceHeadroom * capacity reaches it, else 1/N for the smallest whole N it keeps up with.
double choose_time_scale(double capacity);

class GlassClock {
 public:
  explicit GlassClock(double time_scale) : scale_(time_scale) {}

  // For the glass about to reach `glass_seconds`: waits while it is ahead of the wall clock (at
  // time_scale from the first call), then returns the device seconds since the first call that
  // this glass time stands for, (glass_seconds - first) / time_scale.
  double pace(double glass_seconds);
  double time_scale() const { return scale_; }

 private:
  using Clock = std::chrono::steady_clock;
  double scale_;
  bool started_ = false;
  double glass0_ = 0;
  Clock::time_point wall0_;
};

}  // namespace gs::falcon

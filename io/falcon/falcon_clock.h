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

  // The first step's start: `glass_seconds` stands for device time 0 and for the wall clock now.
  void start(double glass_seconds);
  // For the glass about to step to `glass_seconds` (the step's end): waits until the wall clock,
  // at time_scale from start(), is within a millisecond of that time (live then waits for the
  // device's sample of it), and returns the device seconds since start() that this glass time
  // stands for, (glass_seconds - start) / time_scale. The glass so trails the wall clock by up to
  // one step and that step's computation.
  double pace(double glass_seconds) const;
  double time_scale() const { return scale_; }

 private:
  using Clock = std::chrono::steady_clock;
  double scale_;
  double glass0_ = 0;
  Clock::time_point wall0_ = Clock::now();
};

}  // namespace gs::falcon

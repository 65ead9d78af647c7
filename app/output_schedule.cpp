#include "app/output_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::app {

double next_multiple(double t, double interval) {
  double k = std::floor(t / interval);
  // The division rounds: step k to the least one whose product, as computed, lies above t.
  while (k * interval <= t) k += 1;
  while (k > 1 && (k - 1) * interval > t) k -= 1;
  return k * interval;
}

namespace {

// Whether t is k * interval exactly, as next_multiple computes it (landed steps set the time to
// it).
bool on_multiple(double t, double interval) {
  return t > 0 && std::round(t / interval) * interval == t;
}

}  // namespace

OutputSchedule::OutputSchedule(const OutputSpec& outputs, const SolverSpec& solver, bool frames_on)
    : last_step_(solver.steps), end_time_(solver.dt_auto ? solver.end_time : 0) {
  auto cadence = [&](long long every, double interval) {
    Cadence c;
    if (interval <= 0) {
      c.every = every;
    } else if (solver.dt_auto) {
      c.interval = interval;
    } else {
      c.every = std::llround(interval / solver.dt);
    }
    return c;
  };
  dump_ = cadence(outputs.dump_every, outputs.dump_interval);
  if (frames_on) frame_ = cadence(outputs.frame_every, outputs.frame_interval);
}

bool OutputSchedule::Cadence::due(long long step, double time) const {
  if (every > 0) return step % every == 0;
  if (interval > 0) return step == 0 || on_multiple(time, interval);
  return false;
}

bool OutputSchedule::dump_due(long long step, double time) const {
  return dump_.due(step, time);
}

bool OutputSchedule::frame_due(long long step, double time) const {
  return frame_.due(step, time);
}

bool OutputSchedule::done(long long step, double time) const {
  return step >= last_step_ || (end_time_ > 0 && time >= end_time_);
}

double OutputSchedule::next_landing(double time) const {
  double t = end_time_ > 0 ? end_time_ : std::numeric_limits<double>::infinity();
  for (const Cadence* c : {&dump_, &frame_})
    if (c->interval > 0) t = std::min(t, next_multiple(time, c->interval));
  return t;
}

}  // namespace gs::app

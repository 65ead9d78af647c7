#include "core/time_step.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "core/simulation.h"
#include "core/stability_limits.h"

namespace gs {

void TimeStepRecord::add(double dt, const std::string& limit) {
  min_dt = steps == 0 ? dt : std::min(min_dt, dt);
  max_dt = steps == 0 ? dt : std::max(max_dt, dt);
  sum_dt += dt;
  last_dt = dt;
  ++steps;
  for (auto& [name, count] : governed)
    if (name == limit) {
      ++count;
      return;
    }
  governed.emplace_back(limit, 1);
}

std::string TimeStepRecord::describe() const {
  std::string s = "dt " + limit_value(min_dt) + ".." + limit_value(max_dt) + " s (mean " +
                  limit_value(mean_dt()) + " s over " + std::to_string(steps) +
                  " steps); governed by";
  const char* sep = " ";
  for (const auto& [name, count] : governed) {
    s += sep + name + " " + std::to_string(count);
    sep = ", ";
  }
  return s;
}

namespace {

// ", first bad particle 17, field acceleration" for the particle whose motion set the limit: the
// most accelerated one for the body force limit, the fastest for the others (sound).
std::string first_bad_particle(const StabilityLimit& limit, const Motion& m) {
  const bool force = limit.name == "body force";
  const int id = force ? m.most_accelerated : m.fastest;
  if (id < 0) return "";
  return ", first bad particle " + std::to_string(id) + ", field " +
         (force ? "acceleration" : "velocity");
}

}  // namespace

TimeStepper::TimeStepper(const SimulationSetup& setup, double rho0)
    : setup_(&setup),
      rho0_(rho0),
      adaptive_(setup.solver.dt_auto),
      heat_limit_(heat_dt_limit(setup, rho0)) {}

TimeStepper::Choice TimeStepper::next(long long step, double now) const {
  const SolverSpec& sv = setup_->solver;
  if (!adaptive_) return {sv.dt, "fixed"};
  std::vector<StabilityLimit> limits =
      stability_limits(*setup_, rho0_, std::max(motion_.max_speed, tool_speed_),
                       motion_.max_acceleration, motion_.min_viscosity);
  limits.push_back({"heat", heat_limit_, "the heat terms' per-step factors at most 1"});
  const StabilityLimit* tightest = &limits.front();
  for (const StabilityLimit& l : limits)
    if (l.dt_max < tightest->dt_max) tightest = &l;
  const double dt = sv.dt_safety * tightest->dt_max;
  if (!(dt >= sv.dt_min))
    throw RunError("step " + std::to_string(step) + ": the " + tightest->name +
                   " limit needs dt = " + limit_value(dt) + " s (dt_safety x " + tightest->detail +
                   "), below solver.dt_min = " + limit_value(sv.dt_min) +
                   " s; the glass moves too fast for the scene (largest speed " +
                   limit_value(motion_.max_speed) + " m/s, acceleration " +
                   limit_value(motion_.max_acceleration) + " m/s^2)" +
                   first_bad_particle(*tightest, motion_) +
                   "; remedy: slow the tools, lower gravity or physics.pressure.speed_of_sound, or "
                   "lower solver.dt_min");
  Choice c = dt > sv.dt_max ? Choice{sv.dt_max, "dt_max"} : Choice{dt, tightest->name};
  if (landing_ > now) {
    const double left = landing_ - now;
    if (left <= c.dt) return {left, "landing", true};
    if (left < 2 * c.dt) return {0.5 * left, "landing"};
  }
  return c;
}

TimeStepper::Choice TimeStepper::take(long long step, double now) {
  Choice c = next(step, now);
  record_.add(c.dt, c.limit);
  return c;
}

}  // namespace gs

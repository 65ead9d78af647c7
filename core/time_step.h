// Each step's dt. Fixed (solver.dt a number): that dt. Adaptive (solver.dt: auto): dt_safety times
// the tightest of the stability limits that `validate` checks (core/stability_limits.h: the force
// terms' own, body force, and the heat terms'), taken at the state's motion — the largest particle
// speed and the largest acceleration of the last step, measured with the executor's
// parallel_reduce (core/time_step_motion.h) — and capped at dt_max. A step whose limit needs less
// than dt_min stops the run (RunError naming the step, the limit and the remedy). The limits
// depend only on the setup and the measured motion, both the same bits for any thread count and
// after a resume (the snapshot keeps the acceleration), so the sequence of dts is too.
//
// Adaptive steps also land on times given from outside (output times, solver.end_time, set by the
// run loop from the current time alone, so a resumed run lands the same): a step that would pass
// the landing time ends exactly on it, and one that would leave less than a step before it takes
// half the remainder, so no sliver of a step follows.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace gs {

struct SimulationSetup;

// What the adaptive dt reads of the state after a step.
struct Motion {
  double max_speed = 0;         // [m/s] over all particles
  double max_acceleration = 0;  // [m/s^2] over the particles that integrate (not held or frozen)
  int fastest = -1;             // [-] id of a particle at max_speed; -1: unknown (a restored state)
  int most_accelerated = -1;    // [-] id of a particle at max_acceleration; -1: unknown
  // [Pa s] the lowest viscosity the next step gives a particle that integrates (from its
  // temperature, as the step will); 0: none measured (viscosity off, or every particle held)
  double min_viscosity = 0;
};

// The dts a run took: min / mean / max and how often each limit set the step.
struct TimeStepRecord {
  long long steps = 0;
  double min_dt = 0, max_dt = 0, sum_dt = 0, last_dt = 0;   // [s]
  std::vector<std::pair<std::string, long long>> governed;  // limit name -> steps, first seen first
  void add(double dt, const std::string& limit);
  double mean_dt() const { return steps > 0 ? sum_dt / steps : 0; }
  // "dt 1.2e-05..0.000267 s (mean 0.000211 s over 1000 steps); governed by sound (CFL) 980, ..."
  std::string describe() const;
};

class TimeStepper {
 public:
  TimeStepper() = default;
  // setup must outlive the stepper (the backend's own copy).
  TimeStepper(const SimulationSetup& setup, double rho0);

  bool adaptive() const { return adaptive_; }
  // [s] The next adaptive step ends no later than t; infinity: no bound. Fixed steps ignore it.
  void set_landing(double t) { landing_ = t; }
  double landing() const { return landing_; }
  void set_motion(const Motion& m) { motion_ = m; }
  // [m/s] The sound limit holds at least at this speed: the fastest scripted tweezers speed
  // (core/tool_path.h), which gripped glass takes at once, before any particle shows it.
  void set_tool_speed(double v) { tool_speed_ = v; }
  const Motion& motion() const { return motion_; }

  struct Choice {
    double dt = 0;       // [s]
    std::string limit;   // what set it: a stability limit's name, "dt_max", "landing" or "fixed"
    bool lands = false;  // the step ends on the landing time: the time becomes it exactly
  };
  // The dt of the next step at time `now`; `step` is its number for the dt_min message.
  Choice next(long long step, double now) const;
  // next(), recorded.
  Choice take(long long step, double now);
  const TimeStepRecord& record() const { return record_; }

 private:
  const SimulationSetup* setup_ = nullptr;
  double rho0_ = 0;
  bool adaptive_ = false;
  double heat_limit_ = 0;  // [s] the heat terms' (constant) limit
  double landing_ = std::numeric_limits<double>::infinity();
  Motion motion_;
  double tool_speed_ = 0;  // [m/s]
  TimeStepRecord record_;
};

}  // namespace gs

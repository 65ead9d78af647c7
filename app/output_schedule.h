// When a run writes its outputs and ends: dumps and frames every N steps or every T simulated
// seconds (at t = k T exactly), and the end at solver.steps or, with dt auto, solver.end_time.
// With a fixed dt an interval is a whole number of steps (validate checks it) and is counted in
// steps; with dt auto the simulation lands its steps on the output times and the end time
// (Simulation::set_landing), and the next landing is a function of the time alone, so a resumed
// run takes the same steps.
#pragma once

#include "core/sim_spec.h"
#include "io/scenario.h"

namespace gs::app {

class OutputSchedule {
 public:
  OutputSchedule(const OutputSpec& outputs, const SolverSpec& solver, bool frames_on);

  bool dump_due(long long step, double time) const;
  bool frame_due(long long step, double time) const;
  bool done(long long step, double time) const;
  // [s] the next time after `time` that a step must land on; infinity when none.
  double next_landing(double time) const;

 private:
  struct Cadence {
    long long every = 0;  // [steps] 0 = not by steps
    double interval = 0;  // [s] 0 = not by time
    bool due(long long step, double time) const;
  };
  Cadence dump_, frame_;
  long long last_step_;
  double end_time_;  // [s] 0 = none
};

// [s] The least k * interval (k a whole number) above t.
double next_multiple(double t, double interval);

}  // namespace gs::app

// Progress on stderr while a run goes: one updating line on a terminal, plain lines otherwise.
#pragma once

#include <chrono>
#include <string>

#include "core/simulation.h"

namespace gs::app {

class Progress {
 public:
  // end_time > 0: the run ends at that simulated time (dt auto), and progress counts in time.
  Progress(long long first_step, long long last_step, double first_time, double end_time,
           bool quiet);
  // Whether a line is due at this step; stats are costly on a GPU, so ask before computing them.
  bool due(long long step, double sim_time);
  void update(long long step, double sim_time, const StepStats& stats);
  void done();

 private:
  using Clock = std::chrono::steady_clock;
  // [%] how much of the run is done
  int percent(long long step, double sim_time) const;
  long long first_, last_;
  double first_time_, end_time_;
  bool quiet_, terminal_;
  Clock::time_point start_, last_print_;
  int next_percent_ = 10;
  bool printed_ = false;
};

}  // namespace gs::app

// Temperature error between two runs (docs/accuracy.md): both temperature fields are evaluated at
// every particle of both runs by the same normalised SPH interpolation (Shepard), so runs of any
// resolution and particle order compare and identical runs differ by exactly 0.
#pragma once

#include "analysis/body_cloud.h"

namespace gs::analysis {

struct TemperatureError {
  bool available = false;  // both runs have a temperature field
  double l2 = 0;           // [degC] RMS of T_b(x) - T_a(x) over the compared points
  double linf = 0;         // [degC] largest |T_b(x) - T_a(x)|
  double mean = 0;         // [degC] mean of T_b(x) - T_a(x): a uniform offset shows as itself
  int compared = 0;        // [-] points of either run inside both kernels' support
  int outside = 0;         // [-] points outside the other run's support, left out
};

// T_c(x) = sum_j V_j T_j W(|x - x_j|, h) / sum_j V_j W(|x - x_j|, h) over cloud c.
TemperatureError temperature_error(const BodyCloud& a, const BodyCloud& b);

}  // namespace gs::analysis

// The motion the adaptive dt reads after a step (core/time_step.h): the largest speed over all
// particles and the largest acceleration over those that integrate, in one parallel_reduce. max is
// exact in any grouping, so every thread count (and a resumed run) gives the same bits.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/executor.h"
#include "core/particle_state.h"
#include "core/time_step.h"

namespace gs {

// Squared speed and acceleration maxima.
struct MotionSquares {
  double v2 = 0, a2 = 0;
};

template <typename Real, Executor Exec>
Motion measure_motion(Exec& exec, const ParticleView<Real>& p) {
  const MotionSquares m = exec.parallel_reduce(
      "dt auto", p.n, MotionSquares{},
      [=] GS_HD(int i) {
        const double vx = p.vx[i], vy = p.vy[i], vz = p.vz[i];
        const double ax = p.ax[i], ay = p.ay[i], az = p.az[i];
        const bool still = (p.flags[i] & (flag::kFixed | flag::kFrozen)) != 0;
        return MotionSquares{vx * vx + vy * vy + vz * vz,
                             still ? 0.0 : ax * ax + ay * ay + az * az};
      },
      [] GS_HD(MotionSquares a, MotionSquares b) {
        return MotionSquares{a.v2 > b.v2 ? a.v2 : b.v2, a.a2 > b.a2 ? a.a2 : b.a2};
      });
  return {std::sqrt(m.v2), std::sqrt(m.a2)};
}

}  // namespace gs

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

// Squared speed and acceleration maxima and the ids of the particles that hold them (the lower id
// on a tie, so the pick too is exact in any grouping).
struct MotionSquares {
  double v2 = 0, a2 = 0;
  int fastest = -1, most_accelerated = -1;  // [-] particle ids; -1: none
};

GS_HD GS_INLINE bool holds_max(double a, int id_a, double b, int id_b) {
  return a > b || (a == b && id_b < 0) || (a == b && id_a >= 0 && id_a < id_b);
}

template <typename Real, Executor Exec>
Motion measure_motion(Exec& exec, const ParticleView<Real>& p) {
  const MotionSquares m = exec.parallel_reduce(
      "dt auto", p.n, MotionSquares{},
      [=] GS_HD(int i) {
        const double vx = p.vx[i], vy = p.vy[i], vz = p.vz[i];
        const double ax = p.ax[i], ay = p.ay[i], az = p.az[i];
        const bool still = (p.flags[i] & (flag::kFixed | flag::kFrozen)) != 0;
        return MotionSquares{vx * vx + vy * vy + vz * vz, still ? 0.0 : ax * ax + ay * ay + az * az,
                             p.id[i], p.id[i]};
      },
      [] GS_HD(MotionSquares a, MotionSquares b) {
        const bool av = holds_max(a.v2, a.fastest, b.v2, b.fastest);
        const bool aa = holds_max(a.a2, a.most_accelerated, b.a2, b.most_accelerated);
        return MotionSquares{av ? a.v2 : b.v2, aa ? a.a2 : b.a2, av ? a.fastest : b.fastest,
                             aa ? a.most_accelerated : b.most_accelerated};
      });
  return {std::sqrt(m.v2), std::sqrt(m.a2), m.fastest, m.most_accelerated};
}

}  // namespace gs

// The bounded box all particles live in (SPEC.md 2.2): a particle that crosses a wall is put back
// on it and keeps `restitution` of its normal velocity, reversed.
#pragma once

#include "core/particle_state.h"
#include "core/step_params.h"

namespace gs {

template <typename Real>
GS_HD GS_INLINE void wall_axis(Real& x, Real& v, Real lo, Real hi, Real restitution) {
  if (x < lo) {
    x = lo;
    if (v < 0) v = -restitution * v;
  } else if (x > hi) {
    x = hi;
    if (v > 0) v = -restitution * v;
  }
}

template <typename Real>
GS_HD GS_INLINE void domain_box(const ParticleView<Real>& p, const StepParams<Real>& sp, int i) {
  wall_axis(p.x[i], p.vx[i], sp.lo_x, sp.hi_x, sp.restitution);
  wall_axis(p.y[i], p.vy[i], sp.lo_y, sp.hi_y, sp.restitution);
  wall_axis(p.z[i], p.vz[i], sp.lo_z, sp.hi_z, sp.restitution);
}

}  // namespace gs

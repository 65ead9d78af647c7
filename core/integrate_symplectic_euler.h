// Symplectic (semi-implicit) Euler time integration (SPEC.md 2.26, 2.27):
// v(t + dt) = v(t) + dt a, x(t + dt) = x(t) + dt v(t + dt). Held particles stay put; frozen ones
// take only v + dt a here, and their piece then moves rigidly (core/rigid_pieces_carlson2004.h);
// gripped particles move with their tweezers' point M, plus dt times their tool acceleration (the
// thesis's drift toward S with physics.tweezers.attract_gripped; zero without): the tweezers hold
// firmly, pressure and viscosity do not pull particles out of them.
#pragma once

#include <cstdint>

#include "core/particle_state.h"
#include "core/step_params.h"

namespace gs {

// (2.26, 2.27)
template <typename Real>
GS_HD GS_INLINE void integrate_symplectic_euler(const ParticleView<Real>& p,
                                                const StepParams<Real>& sp, int i) {
  const std::uint32_t f = p.flags[i];
  if (f & flag::kFixed) {
    p.vx[i] = p.vy[i] = p.vz[i] = 0;
    return;
  }
  if (f & flag::kFrozen) {
    p.vx[i] += sp.dt * p.ax[i];
    p.vy[i] += sp.dt * p.ay[i];
    p.vz[i] += sp.dt * p.az[i];
    return;
  }
  if (f & flag::kGripped) {
    const TweezersParams<Real>& t = sp.tool[tool_of(f)];
    p.vx[i] = t.vx + sp.dt * p.ax[i];
    p.vy[i] = t.vy + sp.dt * p.ay[i];
    p.vz[i] = t.vz + sp.dt * p.az[i];
  } else {
    p.vx[i] += sp.dt * p.ax[i];
    p.vy[i] += sp.dt * p.ay[i];
    p.vz[i] += sp.dt * p.az[i];
  }
  p.x[i] += sp.dt * p.vx[i];
  p.y[i] += sp.dt * p.vy[i];
  p.z[i] += sp.dt * p.vz[i];
}

}  // namespace gs

// The walls of the bounded box all particles live in (SPEC.md 2.2), each with its boundary
// condition. A particle that crossed a wall this step is put back on it and keeps `restitution`
// of its normal velocity, reversed; the change of normal velocity dv_n is the wall's impulse per
// mass. Its tangential velocity v_t then (the wall at rest):
//   free slip  keeps v_t;
//   no slip    loses it: v_t = 0, and so does a particle within `reach` (half a spacing: the
//              glass it stands for touches the wall) that did not cross it. The surface layer has
//              a density deficit, so its WCSPH pressure is tensile and lifts a base resting on the
//              wall by up to a few tenths of a spacing while the initial lattice relaxes; with
//              contact only past the wall the base slid meanwhile, 0.5 mm in 0.1 s for a slumping
//              cube (tests/core/wall_contact_coulomb_test.cpp).
//   friction   Coulomb friction (the impulse form used for granular and rigid-body contact, e.g.
//              Mirtich & Canny 1995): |v_t| shrinks by mu dv_n, to 0 at most (sticking). Under a
//              steady normal load a per mass (dv_n = a dt each step) a sliding particle so
//              decelerates at mu a: on a slope, g (sin - mu cos), and it sticks for mu >= tan.
// The tangential position takes the same change times dt, so that it follows the final velocity
// as the symplectic Euler step does (x += dt v): a stuck particle stays where it was. The
// condition only removes tangential kinetic energy, so it sets no time step limit.
#pragma once

#include <cmath>

#include "core/particle_state.h"
#include "core/step_params.h"

namespace gs {

// Contact with a wall of normal along one axis: n is the normal component (position xn, velocity
// vn), (xa, va) and (xb, vb) the two tangential ones; sign = +1 for a wall at the low end (the
// particle is past it while xn < wall), -1 for one at the high end.
template <typename Real>
GS_HD GS_INLINE void wall_contact_coulomb_axis(Real& xn, Real& vn, Real& xa, Real& va, Real& xb,
                                               Real& vb, Real wall, Real sign,
                                               const WallParams<Real>& w, Real restitution,
                                               Real dt) {
  const Real v_before = vn;
  if (sign * (xn - wall) < 0) {
    xn = wall;
    if (sign * vn < 0) vn = -restitution * vn;
  } else if (!(w.condition == kWallNoSlip && sign * (xn - wall) <= w.reach)) {
    return;
  }
  if (w.condition == kWallFreeSlip) return;
  Real keep = 0;  // share of v_t kept: 0 for no slip
  if (w.condition == kWallFriction) {
    const Real dvn = sign * (vn - v_before);
    const Real vt = std::sqrt(va * va + vb * vb);
    keep = vt > w.coefficient * dvn ? Real(1) - w.coefficient * dvn / vt : Real(0);
  }
  const Real dva = (keep - 1) * va, dvb = (keep - 1) * vb;
  va += dva;
  vb += dvb;
  xa += dt * dva;
  xb += dt * dvb;
}

// Whether particle i, at predicted velocity vstar, is pressed against a no-slip wall: within its
// reach and not moving away. The implicit viscosity solve (core/viscosity_weiler2018.h) takes its
// velocity as the wall's, 0: a Dirichlet boundary as Weiler et al. 2018 treat walls, so a stiff
// body resting on the floor is held by it inside the solve rather than only by the clamp after.
template <typename Real>
GS_HD GS_INLINE bool pressed_on_no_slip_wall(const ParticleView<Real>& p,
                                             const StepParams<Real>& sp, int i,
                                             const Vec3<double>& vstar) {
  const Real r[3] = {p.x[i], p.y[i], p.z[i]};
  const double v[3] = {vstar.x, vstar.y, vstar.z};
  const Real lo[3] = {sp.lo_x, sp.lo_y, sp.lo_z}, hi[3] = {sp.hi_x, sp.hi_y, sp.hi_z};
  for (int a = 0; a < 3; ++a) {
    const WallParams<Real>&wl = sp.wall[2 * a], &wh = sp.wall[2 * a + 1];
    if (wl.condition == kWallNoSlip && !(r[a] > lo[a] + wl.reach) && !(v[a] > 0)) return true;
    if (wh.condition == kWallNoSlip && !(r[a] < hi[a] - wh.reach) && !(v[a] < 0)) return true;
  }
  return false;
}

// Every wall in turn for particle i (the sides x, then y, then the floor and ceiling).
template <typename Real>
GS_HD GS_INLINE void wall_contact_coulomb(const ParticleView<Real>& p, const StepParams<Real>& sp,
                                          int i) {
  const Real e = sp.restitution, dt = sp.dt;
  Real &x = p.x[i], &y = p.y[i], &z = p.z[i], &vx = p.vx[i], &vy = p.vy[i], &vz = p.vz[i];
  wall_contact_coulomb_axis(x, vx, y, vy, z, vz, sp.lo_x, Real(1), sp.wall[kWallXMin], e, dt);
  wall_contact_coulomb_axis(x, vx, y, vy, z, vz, sp.hi_x, Real(-1), sp.wall[kWallXMax], e, dt);
  wall_contact_coulomb_axis(y, vy, x, vx, z, vz, sp.lo_y, Real(1), sp.wall[kWallYMin], e, dt);
  wall_contact_coulomb_axis(y, vy, x, vx, z, vz, sp.hi_y, Real(-1), sp.wall[kWallYMax], e, dt);
  wall_contact_coulomb_axis(z, vz, x, vx, y, vy, sp.lo_z, Real(1), sp.wall[kWallZMin], e, dt);
  wall_contact_coulomb_axis(z, vz, x, vx, y, vy, sp.hi_z, Real(-1), sp.wall[kWallZMax], e, dt);
}

}  // namespace gs

// Tweezers with the thesis's constriction correction (SPEC.md 2.6, attraction 2.39): without it a
// pinched group dragged at device speed leaves its neighbours' support before viscosity can pull
// them along, and no neck or spike forms.
// Rules per tweezers with point M, grip radius M_r and start point S (= M when the grip closed):
// - grip closes: particles within M_r of M hotter than grip_temperature become gripped and follow M
//   (core/integrate_symplectic_euler.h: velocity of M plus this step's attraction drift);
// - a gripped particle farther than M_r from M becomes adjacent and stops following M;
// - adjacent: not gripped and in M's band [M_r, 2 M_r) or within 2 M_r of S;
// - attraction: adjacent particles near S toward S, in M's band toward S and M; gripped toward S;
// - grip opens: every particle of that tweezers is let go.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/particle_state.h"
#include "core/step_params.h"
#include "core/vec3.h"

namespace gs {

// Updates the kGripped / kAdjacent flags and tweezers index of particle i for this step.
template <typename Real>
GS_HD GS_INLINE void tweezers_grip(const ParticleView<Real>& p, const StepParams<Real>& sp, int i) {
  std::uint32_t f = p.flags[i];
  if (f & flag::kFixed) return;
  const bool hot = !p.temperature || p.temperature[i] > sp.grip_temperature;
  bool adjacent = false;
  for (int t = 0; t < sp.tweezers_count; ++t) {
    const TweezersParams<Real>& tp = sp.tool[t];
    const bool mine = (f & flag::kGripped) && tool_of(f) == t;
    if (mine && !tp.active) f &= ~(flag::kGripped | flag::kToolMask);
    if (!tp.active) continue;
    const Real mx = p.x[i] - tp.mx, my = p.y[i] - tp.my, mz = p.z[i] - tp.mz;
    const Real sx = p.x[i] - tp.sx, sy = p.y[i] - tp.sy, sz = p.z[i] - tp.sz;
    const Real dm2 = mx * mx + my * my + mz * mz, ds2 = sx * sx + sy * sy + sz * sz;
    const Real r2 = tp.radius * tp.radius;
    if (tp.started && !(f & flag::kGripped) && dm2 < r2 && hot)
      f = (f & ~flag::kToolMask) | flag::kGripped |
          (static_cast<std::uint32_t>(t) << flag::kToolShift);
    else if (mine && !(dm2 < r2))
      f &= ~(flag::kGripped | flag::kToolMask);
    if (!(f & flag::kGripped) && (dm2 < Real(4) * r2 || ds2 < Real(4) * r2)) adjacent = true;
  }
  p.flags[i] = adjacent ? (f | flag::kAdjacent) : (f & ~flag::kAdjacent);
}

template <typename Real>
GS_HD GS_INLINE Vec3<Real> unit_toward(Real dx, Real dy, Real dz) {
  const Real len = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(len > Real(0))) return {};
  return {dx / len, dy / len, dz / len};
}

// (2.39) f = k_p (p_t - p_n) / |p_t - p_n| toward each target p_t; returns the acceleration.
template <typename Real>
GS_HD GS_INLINE Vec3<Real> tweezers_attraction(const ParticleView<Real>& p,
                                               const StepParams<Real>& sp, int i) {
  const std::uint32_t f = p.flags[i];
  Vec3<Real> a;
  if (!(f & (flag::kGripped | flag::kAdjacent))) return a;
  for (int t = 0; t < sp.tweezers_count; ++t) {
    const TweezersParams<Real>& tp = sp.tool[t];
    if (!tp.active) continue;
    const Real mx = tp.mx - p.x[i], my = tp.my - p.y[i], mz = tp.mz - p.z[i];
    const Real sx = tp.sx - p.x[i], sy = tp.sy - p.y[i], sz = tp.sz - p.z[i];
    const Real r2 = tp.radius * tp.radius;
    const Real dm2 = mx * mx + my * my + mz * mz, ds2 = sx * sx + sy * sy + sz * sz;
    const bool gripped = (f & flag::kGripped) && tool_of(f) == t;
    const bool band = !(f & flag::kGripped) && !(dm2 < r2) && dm2 < Real(4) * r2;
    const bool near_start = !(f & flag::kGripped) && ds2 < Real(4) * r2;
    if (gripped || band || near_start) a += unit_toward(sx, sy, sz) * sp.attraction;
    if (band) a += unit_toward(mx, my, mz) * sp.attraction;
  }
  return a;
}

}  // namespace gs

// Tweezers with the thesis's constriction correction (SPEC.md 2.6, attraction 2.39): without it a
// pinched group dragged at device speed leaves its neighbours' support before viscosity can pull
// them along, and no neck or spike forms.
// Rules per tweezers with point M, grip radius M_r and start point S (= M when the grip closed):
// - grip closes: particles within M_r of M hotter than grip_temperature become gripped and follow M
//   (core/integrate_symplectic_euler.h: the velocity of M, plus with attract_gripped the drift
//   dt k_p toward S that the attraction gives a particle whose velocity is set each step);
// - a gripped particle farther than M_r from M becomes adjacent and stops following M;
// - adjacent: not gripped and in M's band [M_r, 2 M_r) or within 2 M_r of S;
// - attraction: adjacent particles near S toward S, in M's band toward S and M; gripped ones toward
//   S only with attract_gripped (the thesis's rule; it scales with dt and vanishes as dt -> 0:
//   pull-spike at dt 1e-3 then split 0.15 s before its run at 1e-4; without it they agree);
// - grip opens: every particle of that tweezers is let go.
// TweezersGrip is a per-particle term (core/particle_terms.h), TweezersAttraction a force term
// (core/force_terms.h); the tool commands of the step are StepParams::tool.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/gs_hd.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/vec3.h"

namespace gs {

struct TweezersGrip {
  template <typename Real>
  struct Params {
    int tweezers = 0;           // constriction-corrected tweezers on
    Real grip_temperature = 0;  // [degC] colder particles are not gripped
  };

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return {s.physics.tweezers ? 1 : 0, static_cast<Real>(s.physics.grip_temperature)};
  }
  template <typename Real>
  GS_HD static bool on(const Params<Real>& q) {
    return q.tweezers;
  }

  // Updates the kGripped / kAdjacent flags and tweezers index of particle i for this step.
  template <typename Real, typename SP>
  GS_HD static void apply(const Params<Real>& q, const SP& sp, const ParticleView<Real>& p, int i) {
    std::uint32_t f = p.flags[i];
    if (f & flag::kFixed) return;
    const bool hot = !p.temperature || p.temperature[i] > q.grip_temperature;
    bool adjacent = false;
    for (int t = 0; t < sp.tweezers_count; ++t) {
      const auto& tp = sp.tool[t];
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
};

template <typename Real>
GS_HD GS_INLINE Vec3<Real> unit_toward(Real dx, Real dy, Real dz) {
  const Real len = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(len > Real(0))) return {};
  return {dx / len, dy / len, dz / len};
}

struct TweezersAttraction {
  template <typename Real>
  struct Params {
    int attracting = 0;       // tweezers on
    Real attraction = 0;      // [m/s^2] the attraction acceleration (k_p of 2.39)
    int attract_gripped = 0;  // gripped particles too, toward S (the thesis's per-step rule)
  };

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return {s.physics.tweezers ? 1 : 0, static_cast<Real>(s.physics.attraction),
            s.physics.attract_gripped ? 1 : 0};
  }
  // Toward S and M at once in the band: counted twice in the body-force dt limit.
  static double body_acceleration(const SimulationSetup& s) {
    return s.physics.tweezers ? 2.0 * s.physics.attraction : 0.0;
  }

  template <typename Real, typename SP>
  GS_HD static bool acts(const Params<Real>& q, const SP&, const ParticleView<Real>&, int) {
    return q.attracting;
  }
  // (2.39) f = k_p (p_t - p_n) / |p_t - p_n| toward each target p_t; returns the acceleration.
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(const Params<Real>& q, const SP& sp,
                                       const ParticleView<Real>& p, int i, const Real*) {
    const std::uint32_t f = p.flags[i];
    Vec3<Real> a;
    if (!(f & (flag::kGripped | flag::kAdjacent))) return a;
    for (int t = 0; t < sp.tweezers_count; ++t) {
      const auto& tp = sp.tool[t];
      if (!tp.active) continue;
      const Real mx = tp.mx - p.x[i], my = tp.my - p.y[i], mz = tp.mz - p.z[i];
      const Real sx = tp.sx - p.x[i], sy = tp.sy - p.y[i], sz = tp.sz - p.z[i];
      const Real r2 = tp.radius * tp.radius;
      const Real dm2 = mx * mx + my * my + mz * mz, ds2 = sx * sx + sy * sy + sz * sz;
      const bool gripped = q.attract_gripped && (f & flag::kGripped) && tool_of(f) == t;
      const bool band = !(f & flag::kGripped) && !(dm2 < r2) && dm2 < Real(4) * r2;
      const bool near_start = !(f & flag::kGripped) && ds2 < Real(4) * r2;
      if (gripped || band || near_start) a += unit_toward(sx, sy, sz) * q.attraction;
      if (band) a += unit_toward(mx, my, mz) * q.attraction;
    }
    return a;
  }
};

}  // namespace gs

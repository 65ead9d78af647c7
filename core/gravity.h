// Gravity, the body force of the Navier-Stokes equation (SPEC.md 2.12), along -z by default. A
// per-particle force term (core/force_terms.h).
#pragma once

#include "core/gs_hd.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/vec3.h"

namespace gs {

struct Gravity {
  template <typename Real>
  struct Params {
    Real gx = 0, gy = 0, gz = 0;  // [m/s^2] gravity; zero when off
  };

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    const PhysicsSpec& ph = s.physics;
    if (!ph.gravity) return {};
    return {static_cast<Real>(ph.gravity_vector.x), static_cast<Real>(ph.gravity_vector.y),
            static_cast<Real>(ph.gravity_vector.z)};
  }
  // Counted in the body-force dt limit (core/stability_limits.h).
  static double body_acceleration(const SimulationSetup& s) {
    return s.physics.gravity ? length(s.physics.gravity_vector) : 0.0;
  }

  // Acts on every particle that moves (zero while off).
  template <typename Real, typename SP>
  GS_HD static bool acts(const Params<Real>&, const SP&, const ParticleView<Real>&, int) {
    return true;
  }
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(const Params<Real>& q, const SP&, const ParticleView<Real>&,
                                       int, const Real*) {
    return {q.gx, q.gy, q.gz};
  }
};

}  // namespace gs

// Cooling of surface particles by air (SPEC.md 2.19): dT_s = alpha (T_r - T_s) per step. kSi:
// Newton cooling, alpha = htc A / (m c_p) dt with A = spacing^2 (surface_heat_factor);
// kThesisPerStep: the thesis's alpha. A surface heat term (core/surface_heat_terms.h).
#pragma once

#include "core/gs_hd.h"
#include "core/simulation.h"
#include "core/surface_particles.h"

namespace gs {

struct AirCooling {
  static constexpr const char* kName = "air cooling";

  template <typename Real>
  struct Params {
    Real air_cooling = 0;      // [-] per-step fraction alpha of (T_r - T_s)
    Real air_temperature = 0;  // [degC] T_r
  };

  static double per_step_fraction(const SimulationSetup& s) {
    const PhysicsSpec& ph = s.physics;
    return ph.heat_model == HeatModel::kSi ? ph.air_heat_transfer * surface_heat_factor(s)
                                           : ph.thesis_alpha;
  }
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return {static_cast<Real>(per_step_fraction(s)), static_cast<Real>(s.physics.air_temperature)};
  }
  static const char* knob(bool si) {
    return si ? "physics.heat.air_heat_transfer" : "physics.heat.thesis.alpha";
  }

  // (2.19) sum plus the change of a surface particle at temperature t over one step [degC].
  template <typename Real, typename SP>
  GS_HD static Real add(Real sum, const Params<Real>& q, const SP&, Real, Real, Real, Real t) {
    return sum + q.air_cooling * (q.air_temperature - t);
  }
};

}  // namespace gs

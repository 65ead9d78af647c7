// Heating of surface particles by the burner flame (SPEC.md 2.20):
// dT_s = alpha_b (T_b - T_s) (1 - r_t / r_e) per step inside the flame radius r_e, from every
// burner that is on (StepParams::burner, this step's tool commands). kSi: alpha_b = htc_b A /
// (m c_p) dt with A = spacing^2 (surface_heat_factor); kThesisPerStep: the thesis's alpha_b. A
// surface heat term (core/surface_heat_terms.h).
#pragma once

#include <cmath>

#include "core/gs_hd.h"
#include "core/simulation.h"
#include "core/surface_particles.h"

namespace gs {

struct BurnerHeating {
  static constexpr const char* kName = "burner";

  template <typename Real>
  struct Params {
    Real burner_heating = 0;  // [-] per-step fraction alpha_b of (T_b - T_s) at the flame centre
  };

  static double per_step_fraction(const SimulationSetup& s) {
    const PhysicsSpec& ph = s.physics;
    return ph.heat_model == HeatModel::kSi ? ph.burner_heat_transfer * surface_heat_factor(s)
                                           : ph.thesis_alpha_b;
  }
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return {static_cast<Real>(per_step_fraction(s))};
  }
  static const char* knob(bool si) { return si ? "burner_heat_transfer" : "alpha_b"; }

  // (2.20) sum plus the change of a surface particle at (x, y, z), temperature t, over one step.
  template <typename Real, typename SP>
  GS_HD static Real add(Real sum, const Params<Real>& q, const SP& sp, Real x, Real y, Real z,
                        Real t) {
    Real dt = 0;
    for (int b = 0; b < sp.burner_count; ++b) {
      const auto& bp = sp.burner[b];
      if (!bp.active) continue;
      const Real dx = x - bp.x, dy = y - bp.y, dz = z - bp.z;
      const Real r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r < bp.radius) dt += q.burner_heating * (bp.temperature - t) * (Real(1) - r / bp.radius);
    }
    return sum + dt;
  }
};

}  // namespace gs

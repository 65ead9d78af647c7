// Heating of surface particles by the burner flame (SPEC.md 2.20):
// dT_s = alpha_b (T_b - T_s) (1 - r_t / r_e) inside the flame radius r_e.
// StepParams::burner_heating is alpha_b per step: kSi: htc_b A / (m c_p) dt with A = spacing^2;
// kThesisPerStep: alpha_b.
#pragma once

#include <cmath>

#include "core/step_params.h"

namespace gs {

// (2.20) Temperature change of a surface particle at (x, y, z), temperature t, over one step from
// every burner that is on [degC].
template <typename Real>
GS_HD GS_INLINE Real burner_heating(const StepParams<Real>& sp, Real x, Real y, Real z, Real t) {
  Real dt = 0;
  for (int b = 0; b < sp.burner_count; ++b) {
    const BurnerParams<Real>& bp = sp.burner[b];
    if (!bp.active) continue;
    const Real dx = x - bp.x, dy = y - bp.y, dz = z - bp.z;
    const Real r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r < bp.radius) dt += sp.burner_heating * (bp.temperature - t) * (Real(1) - r / bp.radius);
  }
  return dt;
}

}  // namespace gs

// Cooling of surface particles by air (SPEC.md 2.19): dT_s = alpha (T_r - T_s).
// StepParams::air_cooling is alpha per step: kSi: Newton cooling htc A / (m c_p) dt with A =
// spacing^2; kThesisPerStep: alpha.
#pragma once

#include "core/step_params.h"

namespace gs {

// (2.19) Temperature change of a surface particle at temperature t over one step [degC].
template <typename Real>
GS_HD GS_INLINE Real air_cooling(const StepParams<Real>& sp, Real t) {
  return sp.air_cooling * (sp.air_temperature - t);
}

}  // namespace gs

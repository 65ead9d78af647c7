// Gravity, the body force of the Navier-Stokes equation (SPEC.md 2.12), along -z by default.
#pragma once

#include "core/step_params.h"
#include "core/vec3.h"

namespace gs {

template <typename Real>
GS_HD GS_INLINE Vec3<Real> gravity_acceleration(const StepParams<Real>& sp) {
  return {sp.gx, sp.gy, sp.gz};
}

}  // namespace gs

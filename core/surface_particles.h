// Surface particles (SPEC.md 2.1.7): air is not simulated, so a particle with fewer neighbours,
// i.e. density <= surface_density_ratio * rho0 (thesis: 0.98), counts as touching air.
#pragma once

#include "core/step_params.h"

namespace gs {

template <typename Real>
GS_HD GS_INLINE bool is_surface_particle(const StepParams<Real>& sp, Real rho) {
  return rho <= sp.surface_density;
}

}  // namespace gs

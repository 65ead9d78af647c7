// Surface particles (SPEC.md 2.1.7): air is not simulated, so a particle with fewer neighbours,
// i.e. density <= surface_density_ratio * rho0 (thesis: 0.98), counts as touching air.
#pragma once

#include "core/gs_hd.h"
#include "core/simulation.h"

namespace gs {

// StepParams or any struct with surface_density [kg/m^3].
template <typename Params, typename Real>
GS_HD GS_INLINE bool is_surface_particle(const Params& sp, Real rho) {
  return rho <= sp.surface_density;
}

// [K per W/m^2] per step: the temperature change of a surface particle from a heat flux of 1
// W/m^2 over its exposed area A = spacing^2 for one step, A dt / (m c_p). Host only.
inline double surface_heat_factor(const SimulationSetup& s) {
  const double sp = s.body.spacing;
  const double mass = s.material.density * sp * sp * sp;
  return sp * sp / (mass * s.material.heat_capacity) * s.solver.dt;
}

}  // namespace gs

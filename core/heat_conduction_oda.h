// Heat conduction between neighbours after Oda et al., as the thesis uses it (SPEC.md 2.18):
// dT_i = lambda sum_j (T_j - T_i) W_poly6(r_ij). The pair weight is symmetric, so sum_i dT_i = 0
// and total heat sum m c T is conserved up to rounding. Params::conduction is the per-step factor:
// kSi: D (22 / h^2) (m / rho0) dt with D = conductivity / (density heat_capacity), because
// sum_j V (T_j - T_i) W_poly6 ~ (h^2 / 22) lap T; kThesisPerStep: lambda s^3 (the kernel evaluated
// with lengths in lattice spacings s). Explicit: the factor times sum_j W_ij (the rest lattice's,
// without the particle itself) must stay at or below 1. Summed in the step's colour pass
// (core/step.h), the one pair term of the temperature.
#pragma once

#include "core/gs_hd.h"
#include "core/kernels_muller2003.h"
#include "core/particle_state.h"
#include "core/simulation.h"

namespace gs {

struct HeatConductionOda {
  static constexpr const char* kName = "conduction";

  template <typename Real>
  struct Params {
    Real conduction = 0;  // [m^3] per-step factor of sum_j (T_j - T_i) W_poly6 (2.18)
  };

  // For a setup whose initial lattice has rest density rho0.
  static double factor(const SimulationSetup& s, double rho0) {
    const PhysicsSpec& ph = s.physics;
    const MaterialSpec& mat = s.material;
    const double sp = s.body.spacing, h = support_radius(s);
    if (ph.heat_model != HeatModel::kSi) return ph.thesis_lambda * sp * sp * sp;
    const double mass = mat.density * sp * sp * sp;
    const double diffusivity = mat.conductivity / (mat.density * mat.heat_capacity);
    return diffusivity * 22.0 / (h * h) * (mass / rho0) * s.solver.dt;
  }
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s, double rho0) {
    return {static_cast<Real>(factor(s, rho0))};
  }
  // The fraction of the difference to the neighbours removed per step: factor sum_j W_ij, taken
  // in working precision as the step uses it.
  template <typename Real>
  static double per_step_fraction(const Params<Real>& q, const KernelCoeffs<Real>& kernel,
                                  double rho0, double mass) {
    return q.conduction * (rho0 / mass - poly6(kernel, Real(0)));
  }
  static const char* knob(bool si) {
    return si ? "material.conductivity / (density heat_capacity)" : "physics.heat.thesis.lambda";
  }

  // (2.18) the pair term for a neighbour at temperature tj of a particle at ti,
  // w = W_poly6(r_ij), before the factor conduction. V: Real or a vector of lanes.
  template <typename V>
  GS_HD static V pair(V ti, V tj, V w) {
    return (tj - ti) * w;
  }
};

}  // namespace gs

// Heat conduction between neighbours after Oda et al., as the thesis uses it (SPEC.md 2.18):
// dT_i = lambda sum_j (T_j - T_i) W_poly6(r_ij). The pair weight is symmetric, so sum_i dT_i = 0
// and total heat sum m c T is conserved up to rounding. StepParams::conduction holds the per-step
// factor: kSi: D (22 / h^2) (m / rho0) dt with D = conductivity / (density heat_capacity), because
// sum_j V (T_j - T_i) W_poly6 ~ (h^2 / 22) lap T; kThesisPerStep: lambda s^3 (the kernel evaluated
// with lengths in lattice spacings s).
#pragma once

#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/step_params.h"

namespace gs {

// Pair term of (2.18) for a neighbour at temperature tj of a particle at ti, w = W_poly6(r_ij).
// V: Real or a CPU lane vector.
template <typename V>
GS_HD GS_INLINE V heat_conduction_pair(V ti, V tj, V w) {
  return (tj - ti) * w;
}

// (2.18) Temperature change of particle i over one step [degC].
template <typename Real>
GS_HD GS_INLINE Real heat_conduction_oda(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                                         const StepParams<Real>& sp, int i) {
  const Real ti = p.temperature[i];
  Real sum = 0;
  for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real r2) {
    sum += heat_conduction_pair(ti, p.temperature[j], poly6(sp.kernel, r2));
  });
  return sp.conduction * sum;
}

}  // namespace gs

// Viscosity force of Mueller et al. 2003 (SPEC.md 2.16) with the viscosity kernel's Laplacian.
// The thesis weights each pair by the neighbour's mu_j, which makes the pair force asymmetric where
// temperatures differ (a hot spot beside cold glass would gain momentum); we weight by the mean
// (mu_i + mu_j) / 2, which equals the thesis form for uniform viscosity and conserves momentum.
#pragma once

#include <cmath>

#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/step_params.h"
#include "core/vec3.h"

namespace gs {

// Pair factor s of (2.16) for a neighbour with viscosity muj and density rhoj at distance r of a
// particle with viscosity mui: the sum a += s (v_j - v_i) over j, times m / rho_i, is the
// acceleration. V: Real or a CPU lane vector.
template <typename Real, typename V>
GS_HD GS_INLINE V viscosity_pair(const StepParams<Real>& sp, V mui, V muj, V rhoj, V r) {
  return (mui + muj) / (Real(2) * rhoj) * viscosity_laplacian(sp.kernel, r);
}

// (2.16) divided by rho_i: a_i = sum_j m (mu_i + mu_j) / 2 (v_j - v_i) / (rho_i rho_j) lap W_visc.
template <typename Real>
GS_HD GS_INLINE Vec3<Real> viscosity_acceleration(const NeighborView<Real>& nb,
                                                  const ParticleView<Real>& p,
                                                  const StepParams<Real>& sp, int i) {
  const Real mui = p.viscosity[i];
  const Real vxi = p.vx[i], vyi = p.vy[i], vzi = p.vz[i];
  Vec3<Real> a;
  for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real r2) {
    const Real s = viscosity_pair(sp, mui, p.viscosity[j], p.density[j], std::sqrt(r2));
    a.x += s * (p.vx[j] - vxi);
    a.y += s * (p.vy[j] - vyi);
    a.z += s * (p.vz[j] - vzi);
  });
  return a * (sp.mass / p.density[i]);
}

}  // namespace gs

// Weakly compressible SPH pressure: equation of state after M. Desbrun, M.-P. Gascuel, "Smoothed
// Particles: A new paradigm for animating highly deformable bodies", EGCAS 1996 (SPEC.md 2.15), and
// the symmetrised pressure force of Mueller et al. 2003 (2.14) with the spiky kernel.
#pragma once

#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/step_params.h"
#include "core/vec3.h"

namespace gs {

// (2.15) p = k_p (rho - rho0), k_p = c^2.
template <typename Real>
GS_HD GS_INLINE Real pressure_wcsph(const StepParams<Real>& sp, Real rho) {
  return sp.stiffness * (rho - sp.rho0);
}

// Pair factor s of (2.14) for a neighbour with pressure pj and density rhoj at distance r of a
// particle with pressure pi: the sum a -= s (r_i - r_j) over j, times m / rho_i, is the
// acceleration (the fused force pass in core/force_pass.h sums it too). V: Real or a CPU lane
// vector.
template <typename Real, typename V>
GS_HD GS_INLINE V pressure_pair(const StepParams<Real>& sp, V pi, V pj, V rhoj, V r) {
  return (pi + pj) / (Real(2) * rhoj) * spiky_grad_factor(sp.kernel, r);
}

// (2.14) divided by rho_i: a_i = -sum_j m (p_i + p_j) / (2 rho_i rho_j) grad W_spiky(r_ij).
// The pair term is antisymmetric, so the force conserves momentum.
template <typename Real>
GS_HD GS_INLINE Vec3<Real> pressure_acceleration(const NeighborView<Real>& nb,
                                                 const ParticleView<Real>& p,
                                                 const StepParams<Real>& sp, int i) {
  const Real pi = p.pressure[i];
  Vec3<Real> a;
  for_each_neighbor(nb, p, i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    const Real s = pressure_pair(sp, pi, p.pressure[j], p.density[j], std::sqrt(r2));
    a.x -= s * dx;
    a.y -= s * dy;
    a.z -= s * dz;
  });
  return a * (sp.mass / p.density[i]);
}

}  // namespace gs

// SPH density summation (SPEC.md 2.13), with the poly6 kernel of Mueller et al. 2003, and the WCSPH
// rest density rho0 of the initial lattice (2.15).
#pragma once

#include <cmath>

#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/step_params.h"

namespace gs {

// (2.13) rho_i = sum_j m W_poly6(r_i - r_j, h), the particle itself included.
// A group's lanes (core/neighbor_groups.h) each sum their share; every lane gets rho_i.
template <typename Real, LaneGroup G = OneLane>
GS_HD GS_INLINE Real density_sph(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                                 const StepParams<Real>& sp, int i, G g = {}) {
  Real sum = 0;
  for_each_neighbor_group(nb, p, i, g,
                          [&](int, Real, Real, Real, Real r2) { sum += poly6(sp.kernel, r2); });
  return sp.mass * g.sum(sum);
}

// The density (2.13) an interior particle of an infinite cubic lattice has: the rest density of the
// equation of state, so the initial lattice interior starts at zero pressure. Host only.
inline double lattice_rest_density(double spacing, double h, double mass) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(h);
  const int reach = static_cast<int>(std::ceil(h / spacing));
  double sum = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c)
        sum += poly6(k, (a * a + b * b + c * c) * spacing * spacing);
  return mass * sum;
}

}  // namespace gs

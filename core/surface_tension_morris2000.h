// Surface tension by the colour field of J. P. Morris, "Simulating surface tension with smoothed
// particle hydrodynamics", Int. J. Numer. Meth. Fluids 33 (2000) 333-353 (SPEC.md 2.21-2.25), a
// continuum surface force. The gradient and Laplacian use differences C_j - C_i (Morris's form):
// the same in the continuum as the thesis's sums of C_j, but zero for a uniform field on a lattice.
#pragma once

#include <cmath>

#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/step_params.h"
#include "core/surface_particles.h"
#include "core/vec3.h"

namespace gs {

// Pair term of (2.21) for a neighbour of density rhoj, w = W_poly6(r_ij), before the factor m.
// V: Real or a CPU lane vector.
template <typename V>
GS_HD GS_INLINE V color_field_pair(V w, V rhoj) {
  return w / rhoj;
}

// Sums of (2.22, 2.23) over the neighbours of a particle, before the factor m. V: Real, or a CPU
// lane vector (one particle per lane).
template <typename V>
struct ColorSums {
  Vec3<V> n;  // [1/m] sum_j (C_j - C_i) / rho_j grad W_poly6
  V lap{};    // [1/m^2] sum_j (C_j - C_i) / rho_j lap W_poly6
};

// Adds a neighbour with colour cj and density rhoj at (dx, dy, dz) = r_i - r_j, r2 = |r_i - r_j|^2
// of a particle with colour ci, where `keep` (true, or a lane mask) holds.
template <typename Real, typename V, typename Keep>
GS_HD GS_INLINE void color_sums_add(ColorSums<V>& s, const StepParams<Real>& sp, Keep keep, V ci,
                                    V cj, V rhoj, V dx, V dy, V dz, V r2) {
  const V w = (cj - ci) / rhoj;
  const V gf = w * poly6_grad_factor(sp.kernel, r2);
  s.n.x = keep ? s.n.x + gf * dx : s.n.x;
  s.n.y = keep ? s.n.y + gf * dy : s.n.y;
  s.n.z = keep ? s.n.z + gf * dz : s.n.z;
  s.lap = keep ? s.lap + w * poly6_laplacian(sp.kernel, r2) : s.lap;
}

// (2.24, 2.25) the acceleration f / rho_i of a surface particle from its sums.
template <typename Real>
GS_HD GS_INLINE Vec3<Real> surface_tension_from_sums(const ColorSums<Real>& s,
                                                     const StepParams<Real>& sp, Real rho_i) {
  Vec3<Real> n = s.n;
  Real lap = s.lap;
  n *= sp.mass;
  lap *= sp.mass;
  const Real len = length(n);
  // Below 1e-3 / h the normal is rounding noise, not an interface.
  if (!(len * sp.kernel.h > Real(1e-3))) return {};
  return n * (-sp.sigma * lap / (len * rho_i));
}

}  // namespace gs

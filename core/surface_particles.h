// Surface particles (SPEC.md 2.1.7): air is not simulated, so a particle whose neighbourhood is
// one-sided counts as touching air. Two ways to tell (physics.heat.surface_detection):
// - density (the thesis): rho <= surface_density_ratio * rho0. The WCSPH tensile pressure pulls
//   the outer layer back to rho0 within a few hundredths of a second, after which no particle
//   counts (issue #14);
// - offset: the centre of mass of the neighbourhood lies off the particle,
//   o_i = m / (rho0 h) sum_j (x_j - x_i) W_poly6(r_ij), |o_i| >= kSurfaceOffsetShare o_flat, with
//   o_flat the |o| of a particle on a flat face of the rest lattice. Positions only: a denser
//   outer layer keeps its one-sided neighbourhood. Each surface particle then has the exposed
//   area A_i = s^2 min((|o_i| / o_flat)^2, kMaxExposedArea): s^2 on a flat face, more on edges and
//   corners, whose offsets add up from those of their faces (docs/physics.md: the measured totals).
#pragma once

#include <cmath>

#include "core/gs_hd.h"
#include "core/kernels_muller2003.h"
#include "core/simulation.h"
#include "core/vec3.h"

namespace gs {

inline constexpr double kSurfaceOffsetShare = 0.5;  // [-] of o_flat: below it, not surface
inline constexpr double kMaxExposedArea = 3.0;      // [s^2] at most (a lattice corner's 3 faces)

// StepParams or any struct with surface_density [kg/m^3].
template <typename Params, typename Real>
GS_HD GS_INLINE bool is_surface_particle(const Params& sp, Real rho) {
  return rho <= sp.surface_density;
}

// Adds a neighbour at (dx, dy, dz) = x_i - x_j with w = W_poly6(r_ij) to the offset sum
// sum_j (x_j - x_i) W (before the factor m / (rho0 h)), where `keep` (true, or a lane mask) holds.
template <typename V, typename Keep>
GS_HD GS_INLINE void surface_offset_add(Vec3<V>& o, Keep keep, V w, V dx, V dy, V dz) {
  o.x = keep ? o.x - w * dx : o.x;
  o.y = keep ? o.y - w * dy : o.y;
  o.z = keep ? o.z - w * dz : o.z;
}

// The exposed area of a particle with offset sum `o` over s^2: 0 when it is not a surface
// particle. SP: StepParams (mass, rho0, kernel.h, surface_offset_flat).
template <typename Real, typename SP>
GS_HD GS_INLINE Real exposed_area_ratio(const SP& sp, const Vec3<Real>& o) {
  const Real scale = sp.mass / (sp.rho0 * sp.kernel.h * sp.surface_offset_flat);
  const Real ratio = (o.x * o.x + o.y * o.y + o.z * o.z) * (scale * scale);
  const Real share = Real(kSurfaceOffsetShare);
  if (!(ratio >= share * share)) return Real(0);
  return ratio < Real(kMaxExposedArea) ? ratio : Real(kMaxExposedArea);
}

// [-] o_flat: |o| of a particle on a flat face of the rest lattice (spacing s, support h): the
// lattice sums of its half space over those of the whole neighbourhood (m / rho0). Host only.
inline double lattice_face_offset(double h, double s) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(h);
  const int reach = static_cast<int>(std::ceil(h / s));
  double all = 0, half = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double r2 = (a * a + b * b + c * c) * s * s, w = poly6(k, r2);
        all += w;
        if (c <= 0) half += c * s * w;
      }
  return std::abs(half) / (all * h);
}

// [K per W/m^2] per step: the temperature change of a surface particle from a heat flux of 1
// W/m^2 over the area A = spacing^2 for one step, A dt / (m c_p); the step scales it by the
// particle's exposed area ratio under offset detection. Host only.
inline double surface_heat_factor(const SimulationSetup& s) {
  const double sp = s.body.spacing;
  const double mass = s.material.density * sp * sp * sp;
  return sp * sp / (mass * s.material.heat_capacity) * s.solver.dt;
}

}  // namespace gs

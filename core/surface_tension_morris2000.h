// Surface tension by the colour field of J. P. Morris, "Simulating surface tension with smoothed
// particle hydrodynamics", Int. J. Numer. Meth. Fluids 33 (2000) 333-353 (SPEC.md 2.21-2.25), a
// continuum surface force on the surface particles. The gradient and Laplacian use differences
// C_j - C_i (Morris's form): the same in the continuum as the thesis's sums of C_j, but zero for a
// uniform field on a lattice. Capillary waves limit the explicit step (Brackbill et al. 1992):
// dt <= 0.25 sqrt(rho0 h^3 / (2 pi sigma)). A pair force term (core/force_terms.h); the colour
// field C it reads is summed by the step's colour pass (core/step.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/force_pair.h"
#include "core/gs_hd.h"
#include "core/initial_state.h"
#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/stability_limits.h"
#include "core/surface_particles.h"
#include "core/vec3.h"

namespace gs {

struct SurfaceTensionMorris2000 {
  template <typename Real>
  struct Params {
    int surface_tension = 0;      // on
    Real sigma[kMaxMaterials]{};  // [N/m] per material (flag::material_of)
  };

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    Params<Real> q;
    q.surface_tension = s.physics.surface_tension &&
                                s.physics.surface_tension_model == SurfaceTensionModel::kMorris2000
                            ? 1
                            : 0;
    const std::vector<MaterialSpec> materials = setup_materials(s);
    for (std::size_t m = 0; m < materials.size() && m < std::size_t(kMaxMaterials); ++m)
      q.sigma[m] = static_cast<Real>(materials[m].surface_tension);
    return q;
  }
  // The capillary limit of the largest sigma of the bodies' materials.
  static void add_limits(const SimulationSetup& s, double rho0, double,
                         std::vector<StabilityLimit>& out) {
    double sigma = 0;
    for (const MaterialSpec& m : setup_materials(s)) sigma = std::max(sigma, m.surface_tension);
    const double h = support_radius(s);
    if (!make<double>(s).surface_tension || !(sigma > 0)) return;
    out.push_back(
        {"surface tension", 0.25 * std::sqrt(rho0 * h * h * h / (2 * std::numbers::pi * sigma)),
         "0.25 sqrt(rho0 h^3 / (2 pi sigma)) at sigma = " + limit_value(sigma) + " N/m", true});
  }
  template <typename Real>
  GS_HD static bool on(const Params<Real>& q) {
    return q.surface_tension;
  }

  // (2.21) C_i = m sum_j W_poly6(r_ij) / rho_j: the pair term for a neighbour of density rhoj,
  // w = W_poly6(r_ij), before the factor m. V: Real or a vector of lanes.
  template <typename V>
  GS_HD static V color_pair(V w, V rhoj) {
    return w / rhoj;
  }
  // (2.21) C_i of one particle outside the step's colour pass (derive_fields: frame 0's colour);
  // the same sum in the same order, so the same bits.
  template <typename Real, typename SP>
  GS_HD static Real color_field(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                                const SP& sp, int i) {
    Real sum = 0;
    for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real r2) {
      sum += color_pair(poly6(sp.kernel, r2), p.density[j]);
    });
    return sp.mass * sum;
  }

  // (2.22, 2.23) the sums n = sum_j (C_j - C_i) / rho_j grad W_poly6 [1/m] (sums 0-2) and
  // lap = sum_j (C_j - C_i) / rho_j lap W_poly6 [1/m^2] (sum 3), before the factor m.
  static constexpr int kSums = 4;
  static constexpr unsigned kReads = read::kColor | read::kDensity;

  // On the particles of the thesis's density flag, whatever physics.heat.surface_detection says:
  // on a one-sided surface its CSF is neither antisymmetric nor bounded, and acting on the offset
  // flag's permanent surface it throws a free 6^3 body 1e10 m within 50 steps; the density flag
  // fades as the surface settles, and with it the force (docs/physics.md).
  template <typename Real, typename SP>
  GS_HD static bool acts(const Params<Real>& q, const SP& sp, const ParticleView<Real>& p, int i) {
    return q.surface_tension && is_surface_particle(sp, p.density[i]);
  }
  // V: Real, or a vector of lanes (then `keep` is a lane mask).
  template <typename Real, typename SP, typename V, typename Keep>
  GS_HD static void add(V* sum, const Params<Real>&, const SP& sp, const ForceOperand<V>& a,
                        const ForceOperand<V>& b, const PairDistance<V>& d, Keep keep) {
    const V w = (b.color - a.color) / b.density;
    const V gf = w * poly6_grad_factor(sp.kernel, d.r2);
    sum[0] = keep ? sum[0] + gf * d.dx : sum[0];
    sum[1] = keep ? sum[1] + gf * d.dy : sum[1];
    sum[2] = keep ? sum[2] + gf * d.dz : sum[2];
    sum[3] = keep ? sum[3] + w * poly6_laplacian(sp.kernel, d.r2) : sum[3];
  }
  // (2.24, 2.25) f / rho_i = -sigma lap n / (|n| rho_i) of a surface particle from its sums.
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(const Params<Real>& q, const SP& sp,
                                       const ParticleView<Real>& p, int i, const Real* sum) {
    Vec3<Real> n{sum[0], sum[1], sum[2]};
    Real lap = sum[3];
    n *= sp.mass;
    lap *= sp.mass;
    const Real len = length(n);
    // Below 1e-3 / h the normal is rounding noise, not an interface.
    if (!(len * sp.kernel.h > Real(1e-3))) return {};
    return n * (-q.sigma[material_of(p.flags[i])] * lap / (len * p.density[i]));
  }
};

}  // namespace gs

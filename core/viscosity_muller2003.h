// Viscosity force of Mueller et al. 2003 (SPEC.md 2.16) with the viscosity kernel's Laplacian.
// The thesis weights each pair by the neighbour's mu_j, which makes the pair force asymmetric where
// temperatures differ (a hot spot beside cold glass would gain momentum); we weight by the mean
// (mu_i + mu_j) / 2, which equals the thesis form for uniform viscosity and conserves momentum.
// The explicit viscosity solver (physics.viscosity.solver: explicit); its dt limit: 15 / h^2 =
// sum_j V_j lap W_visc bounds the explicit operator (Gershgorin), so dt <= rho0 h^2 / (15 mu_max)
// keeps dt nu 2 15 / h^2 <= 2. A pair force term (core/force_terms.h).
#pragma once

#include <vector>

#include "core/force_pair.h"
#include "core/gs_hd.h"
#include "core/kernels_muller2003.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/stability_limits.h"
#include "core/vec3.h"

namespace gs {

struct ViscosityMuller2003 {
  template <typename Real>
  struct Params {
    int explicit_viscosity = 0;  // VFT viscosity on and the explicit solver chosen
  };

  static bool on(const SimulationSetup& s) {
    return s.physics.viscosity && s.physics.viscosity_solver == ViscositySolver::kExplicit;
  }
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return {on(s) ? 1 : 0};
  }
  static void add_limits(const SimulationSetup& s, double rho0, double,
                         std::vector<StabilityLimit>& out) {
    if (!on(s)) return;
    // The largest viscosity a particle can have: the constant, or the clamp's top.
    const bool constant = s.physics.viscosity_constant > 0;
    const double h = support_radius(s),
                 mu = constant ? s.physics.viscosity_constant : s.physics.viscosity_max;
    out.push_back({"viscous", rho0 * h * h / (15.0 * mu),
                   "rho0 h^2 / (15 mu) at mu = physics.viscosity." +
                       std::string(constant ? "constant" : "max") + " = " + limit_value(mu) +
                       " Pa s"});
  }

  // (2.16) a_i = sum_j m (mu_i + mu_j) / 2 (v_j - v_i) / (rho_i rho_j) lap W_visc(r_ij): the sums
  // are sum_j s (v_j - v_i) with the pair factor s below, before the factor m / rho_i.
  static constexpr int kSums = 3;
  static constexpr unsigned kReads = read::kViscosity | read::kDensity | read::kVelocity;

  template <typename Real, typename SP>
  GS_HD static bool acts(const Params<Real>& q, const SP&, const ParticleView<Real>&, int) {
    return q.explicit_viscosity;
  }
  // V: Real, or a vector of lanes (then `keep` is a lane mask).
  template <typename Real, typename SP, typename V, typename Keep>
  GS_HD static void add(V* sum, const Params<Real>&, const SP& sp, const ForceOperand<V>& a,
                        const ForceOperand<V>& b, const PairDistance<V>& d, Keep keep) {
    const V s =
        (a.viscosity + b.viscosity) / (Real(2) * b.density) * viscosity_laplacian(sp.kernel, d.r);
    sum[0] = keep ? sum[0] + s * (b.vx - a.vx) : sum[0];
    sum[1] = keep ? sum[1] + s * (b.vy - a.vy) : sum[1];
    sum[2] = keep ? sum[2] + s * (b.vz - a.vz) : sum[2];
  }
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(const Params<Real>&, const SP& sp,
                                       const ParticleView<Real>& p, int i, const Real* sum) {
    return Vec3<Real>{sum[0], sum[1], sum[2]} * (sp.mass / p.density[i]);
  }
};

}  // namespace gs

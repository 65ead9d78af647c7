// Weakly compressible SPH pressure: equation of state after M. Desbrun, M.-P. Gascuel, "Smoothed
// Particles: A new paradigm for animating highly deformable bodies", EGCAS 1996 (SPEC.md 2.15), and
// the symmetrised pressure force of Mueller et al. 2003 (2.14) with the spiky kernel. Explicit, so
// sound must not cross 0.4 h per step (CFL). A pair force term (core/force_terms.h): the model of
// one.
#pragma once

#include <limits>
#include <vector>

#include "core/force_pair.h"
#include "core/gs_hd.h"
#include "core/kernels_muller2003.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/stability_limits.h"
#include "core/vec3.h"

namespace gs {

struct PressureWcsph {
  template <typename Real>
  struct Params {
    Real stiffness = 0;   // [m^2/s^2] k_p = c^2 (2.15)
    bool tensile = true;  // false: no pressure below zero
  };

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return {static_cast<Real>(s.physics.speed_of_sound * s.physics.speed_of_sound),
            s.physics.pressure_tensile};
  }
  static void add_limits(const SimulationSetup& s, double, double max_speed,
                         std::vector<StabilityLimit>& out) {
    const double h = support_radius(s), c = s.physics.speed_of_sound;
    out.push_back({"sound (CFL)", 0.4 * h / (c + max_speed),
                   "0.4 h / (c + v_max) with h = " + limit_value(h) + " m, c = " + limit_value(c) +
                       " m/s, v_max = " + limit_value(max_speed) + " m/s",
                   true,
                   max_speed > 0 ? 0.4 * h / max_speed : std::numeric_limits<double>::infinity()});
  }

  // (2.15) p = k_p (rho - rho0), from the density pass.
  template <typename Real, typename SP>
  GS_HD static Real pressure(const Params<Real>& q, const SP& sp, Real rho) {
    const Real p = q.stiffness * (rho - sp.rho0);
    return q.tensile || p > Real(0) ? p : Real(0);
  }

  // (2.14) a_i = -sum_j m (p_i + p_j) / (2 rho_i rho_j) grad W_spiky(r_ij): the sums are
  // sum_j -s (r_i - r_j) with the pair factor s below, before the factor m / rho_i. The pair term
  // is antisymmetric, so the force conserves momentum.
  static constexpr int kSums = 3;
  static constexpr unsigned kReads = read::kPressure | read::kDensity;

  template <typename Real, typename SP>
  GS_HD static bool acts(const Params<Real>&, const SP&, const ParticleView<Real>&, int) {
    return true;
  }
  // V: Real, or a vector of lanes (then `keep` is a lane mask).
  template <typename Real, typename SP, typename V, typename Keep>
  GS_HD static void add(V* sum, const Params<Real>&, const SP& sp, const ForceOperand<V>& a,
                        const ForceOperand<V>& b, const PairDistance<V>& d, Keep keep) {
    const V s =
        (a.pressure + b.pressure) / (Real(2) * b.density) * spiky_grad_factor(sp.kernel, d.r);
    sum[0] = keep ? sum[0] - s * d.dx : sum[0];
    sum[1] = keep ? sum[1] - s * d.dy : sum[1];
    sum[2] = keep ? sum[2] - s * d.dz : sum[2];
  }
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(const Params<Real>&, const SP& sp,
                                       const ParticleView<Real>& p, int i, const Real* sum) {
    return Vec3<Real>{sum[0], sum[1], sum[2]} * (sp.mass / p.density[i]);
  }
};

}  // namespace gs

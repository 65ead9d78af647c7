// Surface tension by the cohesion and curvature forces of N. Akinci, G. Akinci, M. Teschner,
// "Versatile surface tension and adhesion for SPH fluids", ACM Trans. Graph. 32(6) 182 (2013),
// eqs. 1-6 (as in SPlisHSPlasH's SurfaceTension_Akinci2013): pair accelerations
//   a_i = -gamma sum_j K_ij [ m C(r_ij) (x_i - x_j) / r_ij + (n_i - n_j) ],
//   K_ij = 2 rho0 / (rho_i + rho_j),  n_i = h sum_j m / rho_j grad W(r_ij),
// with their cohesion spline C. Unlike a CSF it needs no outside phase: a free surface has the
// one-sided neighbourhood that makes n_i and the net cohesion non-zero, whatever the density.
// Each pair term is antisymmetric (equal masses): momentum is conserved exactly. Here grad W is
// that of W_poly6 (the colour pass's kernel); the paper used the cubic spline.
// A pair force term (core/force_terms.h); the normals it reads are summed by the step's colour
// pass (core/step.h). gamma is a coefficient, not sigma: make takes gamma = sigma /
// sigma_per_gamma, the surface tension the two forces give per unit gamma by the mechanical
// (Kirkwood-Buff) definition sigma = int (P_N - P_T) dz over a flat face of the rest lattice,
// times laplace_factor, the measured correction of that calibration on a drop (docs/physics.md).
#pragma once

#include <cmath>

#include <numbers>
#include <vector>

#include "core/force_pair.h"
#include "core/gs_hd.h"
#include "core/kernels_muller2003.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/stability_limits.h"
#include "core/vec3.h"

namespace gs {

struct SurfaceTensionAkinci2013 {
  template <typename Real>
  struct Params {
    int akinci = 0;  // on
    Real gamma = 0;  // [-] sigma / sigma_per_gamma
  };

  // [N/m per unit gamma] The surface tension of the two forces on the rest lattice (spacing s,
  // support h, particle mass m; K = 1, m / rho_j = m / rho0), by sigma = int (P_N - P_T) dz with
  // the virial P_ab = (1/V) sum_pairs (x_i - x_j)_a F_ij,b over a slab, periodic in x and y, whose
  // two faces are normal to z. The WCSPH pressure is left out: it is isotropic where it balances
  // the surface forces (P_N = 0 across a face at rest). Host only.
  static double sigma_per_gamma(double h, double s, double mass);

  // [-] The correction of the flat-face calibration on a settled free sphere 24 across at h = 3
  // spacings (c = 3 m/s), measured; at the default h = 2 spacings the flat face holds (1.00).
  // tensile (the thesis's WCSPH, negative below rho0): Akinci's share of the Laplace pressure,
  // the inner virial pressure of the drop minus that of the same drop without surface tension
  // (the WCSPH free surface's own tension; `LaplaceCalibrationAtThreeSpacings`): 2.26 with the
  // flat-face gamma alone, and 1.98 (the secant through that and a second point; the share is not
  // linear in gamma) makes it 0.97 at 24 across, 1.23 at 16. p >= 0 (pressure.tensile false):
  // the whole Laplace pressure is Akinci's (the clamped WCSPH has no tension); 1.98 gave 1.06 x
  // 2 sigma / R after 0.15 s of settling, 2.10 gives 1.00
  // (`RelaxesNearTheLinearRateAtThreeSpacings`). Linear between the measured support ratios,
  // constant outside them (not measured there). Host only.
  static double laplace_factor(double support_ratio, bool tensile) {
    constexpr double kRatio[] = {2.0, 3.0};
    const double factor[] = {1.0, tensile ? 1.98 : 2.10};
    if (support_ratio <= kRatio[0]) return factor[0];
    if (support_ratio >= kRatio[1]) return factor[1];
    const double t = (support_ratio - kRatio[0]) / (kRatio[1] - kRatio[0]);
    return factor[0] + t * (factor[1] - factor[0]);
  }

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    const bool on = s.physics.surface_tension &&
                    s.physics.surface_tension_model == SurfaceTensionModel::kAkinci2013;
    const double sp = s.body.spacing, mass = s.material.density * sp * sp * sp;
    const double per_gamma =
        sigma_per_gamma(support_radius(s), sp, mass) *
        laplace_factor(s.physics.smoothing_length_ratio, s.physics.pressure_tensile);
    return {on ? 1 : 0, static_cast<Real>(s.material.surface_tension / per_gamma)};
  }
  // Capillary waves limit the explicit step as for any surface tension (Brackbill et al. 1992).
  static void add_limits(const SimulationSetup& s, double rho0, double,
                         std::vector<StabilityLimit>& out) {
    const double sigma = s.material.surface_tension, h = support_radius(s);
    if (!make<double>(s).akinci || !(sigma > 0)) return;
    out.push_back(
        {"surface tension", 0.25 * std::sqrt(rho0 * h * h * h / (2 * std::numbers::pi * sigma)),
         "0.25 sqrt(rho0 h^3 / (2 pi sigma)) at sigma = " + limit_value(sigma) + " N/m", true});
  }
  template <typename Real>
  GS_HD static bool on(const Params<Real>& q) {
    return q.akinci;
  }

  // The cohesion spline C(r) (eq. 4) over its factor 32 / (pi h^9): (h - r)^3 r^3 for
  // h/2 < r < h, 2 (h - r)^3 r^3 - h^6 / 64 for r <= h/2 (repulsive at short range), 0 from h on.
  template <typename Real, typename V>
  GS_HD static V cohesion_shape(const KernelCoeffs<Real>& k, V r) {
    const V d = k.h - r;
    const V c = d * d * d * r * r * r;
    const Real h3 = k.h * k.h * k.h;
    return r < k.h ? (Real(2) * r > k.h ? c : Real(2) * c - h3 * h3 / Real(64)) : V{};
  }

  // Adds the normal's pair term (m / rho_j grad W_poly6, before the factors h m) of a neighbour
  // with density rhoj at (dx, dy, dz) = x_i - x_j, where `keep` (true, or a lane mask) holds.
  template <typename Real, typename V, typename Keep>
  GS_HD static void normal_add(Vec3<V>& n, const KernelCoeffs<Real>& k, Keep keep, V rhoj, V dx,
                               V dy, V dz, V r2) {
    const V g = poly6_grad_factor(k, r2) / rhoj;
    n.x = keep ? n.x + g * dx : n.x;
    n.y = keep ? n.y + g * dy : n.y;
    n.z = keep ? n.z + g * dz : n.z;
  }

  // The sums sum_j K_ij [m C (x_i - x_j) / r + (n_i - n_j)] (sums 0-2), before the factor -gamma.
  static constexpr int kSums = 3;
  static constexpr unsigned kReads = read::kDensity | read::kNormal;
  template <typename Real, typename SP>
  GS_HD static bool acts(const Params<Real>& q, const SP&, const ParticleView<Real>&, int) {
    return q.akinci;
  }
  // V: Real, or a vector of lanes (then `keep` is a lane mask). The particle itself (r = 0) adds
  // nothing.
  template <typename Real, typename SP, typename V, typename Keep>
  GS_HD static void add(V* sum, const Params<Real>&, const SP& sp, const ForceOperand<V>& a,
                        const ForceOperand<V>& b, const PairDistance<V>& d, Keep keep) {
    const KernelCoeffs<Real>& k = sp.kernel;
    const Real c = Real(32) / (Real(std::numbers::pi) * k.h2 * k.h2 * k.h2 * k.h2 * k.h);
    const V kij = Real(2) * sp.rho0 / (a.density + b.density);
    // r + 1e-30: the self pair has dx = dy = dz = 0, so its cohesion is 0 without a branch; for
    // any r > 1e-23 m the sum rounds back to r.
    const V coh = (sp.mass * c) * cohesion_shape(k, d.r) / (d.r + Real(1e-30));
    sum[0] = keep ? sum[0] + kij * (coh * d.dx + (a.nx - b.nx)) : sum[0];
    sum[1] = keep ? sum[1] + kij * (coh * d.dy + (a.ny - b.ny)) : sum[1];
    sum[2] = keep ? sum[2] + kij * (coh * d.dz + (a.nz - b.nz)) : sum[2];
  }
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(const Params<Real>& q, const SP&, const ParticleView<Real>&,
                                       int, const Real* sum) {
    return {-q.gamma * sum[0], -q.gamma * sum[1], -q.gamma * sum[2]};
  }
};

inline double SurfaceTensionAkinci2013::sigma_per_gamma(double h, double s, double mass) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(h);
  const int reach = static_cast<int>(std::ceil(h / s));
  const int layers = 4 * reach + 4;  // bulk in the middle
  double all = 0;                    // sum_j W_poly6 of a full neighbourhood: m / rho0 = 1 / all
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) all += poly6(k, (a * a + b * b + c * c) * s * s);
  auto inside = [&](int layer) { return layer >= 0 && layer < layers; };
  // n_z of each layer: h sum_j (m / rho0) grad_z W_poly6(x_i - x_j), x_i - x_j = -(a, b, c) s.
  double normal[64] = {};
  for (int l = 0; l < layers; ++l)
    for (int a = -reach; a <= reach; ++a)
      for (int b = -reach; b <= reach; ++b)
        for (int c = -reach; c <= reach; ++c)
          if (inside(l + c))
            normal[l] += h / all * poly6_grad_factor(k, (a * a + b * b + c * c) * s * s) * (-c * s);
  const double cc = 32.0 / (std::numbers::pi * std::pow(h, 9));
  double virial = 0;  // over the particles of one column: sum_j [z F_z - (x F_x + y F_y) / 2]
  for (int l = 0; l < layers; ++l)
    for (int a = -reach; a <= reach; ++a)
      for (int b = -reach; b <= reach; ++b)
        for (int c = -reach; c <= reach; ++c) {
          const double r = std::sqrt(double(a * a + b * b + c * c)) * s;
          if (!inside(l + c) || r == 0 || r >= h) continue;
          const double dx = -a * s, dy = -b * s, dz = -c * s;  // x_i - x_j
          // F_ij / gamma = -m [m C(r) (x_i - x_j) / r + (n_i - n_j)]
          const double coh = -mass * mass * cc * cohesion_shape(k, r) / r;
          const double fx = coh * dx, fy = coh * dy;
          const double fz = coh * dz - mass * (normal[l] - normal[l + c]);
          virial += dz * fz - 0.5 * (dx * fx + dy * fy);
        }
  // Each pair is counted from both ends (1/2); the slab's two faces (1/2); a column has area s^2.
  return virial / (4.0 * s * s);
}

}  // namespace gs

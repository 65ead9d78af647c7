// Glass viscosity from temperature by the Vogel-Fulcher-Tammann law (SPEC.md 2.17; H. Vogel 1921,
// G. S. Fulcher 1925, G. Tammann & W. Hesse 1926): log10 mu = A + B / (T - T0), T in degC.
// The law diverges at T0 and explicit SPH cannot step glass at working viscosities, so: particles
// colder than the freeze temperature (where mu reaches freeze_viscosity; T <= T0 included) are
// frozen rigid, and the rest are clamped to [mu_min, mu_max], the explicit step's working range.
// A constant viscosity (mu_constant > 0, for validation cases) replaces the law: every particle has
// it at any temperature and none freezes. The law's constants are those of each particle's
// material (flag::material_of). A per-particle term (core/particle_terms.h).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/gs_hd.h"
#include "core/initial_state.h"
#include "core/particle_state.h"
#include "core/simulation.h"

namespace gs {

struct GlassViscosityVft {
  template <typename Real>
  struct Params {
    int vft_viscosity = 0;  // on (p.viscosity: the field it sets)
    // Per material (kMaxMaterials):
    Real vft_a[kMaxMaterials]{};               // [log10(Pa s)]
    Real vft_b[kMaxMaterials]{};               // [degC]
    Real vft_t0[kMaxMaterials]{};              // [degC]
    Real freeze_temperature[kMaxMaterials]{};  // [degC] below it mu exceeds freeze_viscosity
    Real mu_min = 0, mu_max = 0;               // [Pa s] clamp of the working range
    Real mu_constant = 0;  // [Pa s] > 0: the viscosity of every particle, VFT and freezing off
  };

  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    const PhysicsSpec& ph = s.physics;
    auto r = [](double v) { return static_cast<Real>(v); };
    Params<Real> q;
    q.vft_viscosity = ph.viscosity ? 1 : 0;
    const double log_freeze = std::log10(ph.freeze_viscosity);
    const std::vector<MaterialSpec> materials = setup_materials(s);
    for (std::size_t m = 0; m < materials.size() && m < std::size_t(kMaxMaterials); ++m) {
      const MaterialSpec& mat = materials[m];
      q.vft_a[m] = r(mat.vft_a);
      q.vft_b[m] = r(mat.vft_b);
      q.vft_t0[m] = r(mat.vft_t0);
      // Where even the hottest glass exceeds freeze_viscosity, everything is frozen.
      q.freeze_temperature[m] = log_freeze > mat.vft_a
                                    ? r(mat.vft_t0 + mat.vft_b / (log_freeze - mat.vft_a))
                                    : std::numeric_limits<Real>::max();
    }
    q.mu_min = r(ph.viscosity_min);
    q.mu_max = r(ph.viscosity_max);
    q.mu_constant = r(ph.viscosity_constant);
    return q;
  }
  template <typename Real>
  GS_HD static bool on(const Params<Real>& q) {
    return q.vft_viscosity;
  }

  template <typename Real>
  struct Value {
    Real mu = 0;  // [Pa s]
    bool frozen = false, clamped = false;
  };
  // (2.17) The viscosity of glass of material m at temperature t [degC].
  template <typename Real>
  GS_HD static Value<Real> at(const Params<Real>& q, Real t, int m) {
    if (q.mu_constant > 0) return {q.mu_constant, false, false};
    if (!(t > q.freeze_temperature[m])) return {q.mu_max, true, true};
    const Real ln10 = Real(2.302585092994046);
    const Real mu = std::exp(ln10 * (q.vft_a[m] + q.vft_b[m] / (t - q.vft_t0[m])));
    return {mu > q.mu_max ? q.mu_max : (mu < q.mu_min ? q.mu_min : mu), false,
            mu > q.mu_max || mu < q.mu_min};
  }

  // Sets viscosity[i] and the kFrozen / kClamped flags of particle i.
  template <typename Real, typename SP>
  GS_HD static void apply(const Params<Real>& q, const SP&, const ParticleView<Real>& p, int i) {
    const Value<Real> v = at(q, p.temperature[i], material_of(p.flags[i]));
    std::uint32_t f = p.flags[i] & ~(flag::kFrozen | flag::kClamped);
    if (v.frozen) f |= flag::kFrozen;
    if (v.clamped) f |= flag::kClamped;
    p.viscosity[i] = v.mu;
    p.flags[i] = f;
  }
};

}  // namespace gs

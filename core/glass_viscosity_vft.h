// Glass viscosity from temperature by the Vogel-Fulcher-Tammann law (SPEC.md 2.17; H. Vogel 1921,
// G. S. Fulcher 1925, G. Tammann & W. Hesse 1926): log10 mu = A + B / (T - T0), T in degC.
// The law diverges at T0 and explicit SPH cannot step glass at working viscosities, so: particles
// colder than the freeze temperature (where mu reaches freeze_viscosity; T <= T0 included) are
// frozen rigid, and the rest are clamped to [mu_min, mu_max], the explicit step's working range.
// A constant viscosity (mu_constant > 0, for validation cases) replaces the law: every particle has
// it at any temperature and none freezes.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/particle_state.h"
#include "core/step_params.h"

namespace gs {

// (2.17) Sets viscosity[i] and the kFrozen / kClamped flags of particle i.
template <typename Real>
GS_HD GS_INLINE void glass_viscosity_vft(const ParticleView<Real>& p, const StepParams<Real>& sp,
                                         int i) {
  const Real t = p.temperature[i];
  std::uint32_t f = p.flags[i] & ~(flag::kFrozen | flag::kClamped);
  Real mu = sp.mu_max;
  if (sp.mu_constant > 0) {
    mu = sp.mu_constant;
  } else if (!(t > sp.freeze_temperature)) {
    f |= flag::kFrozen | flag::kClamped;
  } else {
    const Real ln10 = Real(2.302585092994046);
    mu = std::exp(ln10 * (sp.vft_a + sp.vft_b / (t - sp.vft_t0)));
    if (mu > sp.mu_max || mu < sp.mu_min) f |= flag::kClamped;
    mu = mu > sp.mu_max ? sp.mu_max : (mu < sp.mu_min ? sp.mu_min : mu);
  }
  p.viscosity[i] = mu;
  p.flags[i] = f;
}

}  // namespace gs

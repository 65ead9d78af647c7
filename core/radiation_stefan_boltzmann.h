// Radiative heat loss of surface particles, Stefan-Boltzmann law: a surface of emissivity eps at
// absolute temperature T facing surroundings at T_r (the air temperature) loses
// q = eps sigma_SB (T^4 - T_r^4) per area, so a surface particle of exposed area A = spacing^2
// changes by dT = -eps sigma_SB A dt / (m c_p) (T^4 - T_r^4) per step (surface_heat_factor), with
// either heat model. Off while material.emissivity = 0, the default. Explicit, so the linearised
// fraction 4 eps sigma_SB A dt T^3 / (m c_p) counts against the surface terms' limit of 1 per
// step, taken at the hotter of the body's initial temperature and the air. A surface heat term
// (core/surface_heat_terms.h).
#pragma once

#include <algorithm>

#include "core/gs_hd.h"
#include "core/simulation.h"
#include "core/surface_particles.h"

namespace gs {

struct RadiationStefanBoltzmann {
  static constexpr const char* kName = "radiation";
  static constexpr bool kOptional = true;           // named in the stability check only when on
  static constexpr double kSigma = 5.670374419e-8;  // [W/(m^2 K^4)] sigma_SB (SI 2019, exact)
  static constexpr double kZeroCelsius = 273.15;    // [K]

  template <typename Real>
  struct Params {
    int radiating = 0;     // emissivity > 0
    Real radiation = 0;    // [1/K^3] per step: eps sigma_SB A dt / (m c_p)
    Real air_kelvin4 = 0;  // [K^4] T_r^4
  };

  static double per_step_fraction(const SimulationSetup& s) {
    const double t = std::max(s.body.temperature, s.physics.air_temperature) + kZeroCelsius;
    return 4 * factor(s) * t * t * t;
  }
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    const double tr = s.physics.air_temperature + kZeroCelsius;
    return {s.material.emissivity > 0 ? 1 : 0, static_cast<Real>(factor(s)),
            static_cast<Real>(tr * tr * tr * tr)};
  }
  static const char* knob(bool) { return "material.emissivity"; }

  template <typename Real, typename SP>
  GS_HD static Real add(Real sum, const Params<Real>& q, const SP&, Real, Real, Real, Real t) {
    if (!q.radiating) return sum;
    const Real k = t + Real(kZeroCelsius);
    return sum - q.radiation * (k * k * k * k - q.air_kelvin4);
  }

 private:
  static double factor(const SimulationSetup& s) {
    return s.material.emissivity * kSigma * surface_heat_factor(s);
  }
};

}  // namespace gs

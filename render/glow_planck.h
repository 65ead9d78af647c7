// Incandescent glow by Planck's law (Planck 1901), and the thesis's per-channel glow (SPEC 2.38,
// Kanamori 2010 sec. 2.5) with its typo fixed: the printed formula multiplies by (exp(...) - 1),
// Planck's law divides by it. Physical constants are the exact SI values (CODATA 2018); the thesis
// prints h = 6.6260755e-34, k = 1.380658e-23 (older CODATA), a difference below 1e-5 relative.
#pragma once

#include <cmath>

namespace gs::render {

inline constexpr double kPlanck = 6.62607015e-34;    // [J s]
inline constexpr double kBoltzmann = 1.380649e-23;   // [J/K]
inline constexpr double kLightSpeed = 2.99792458e8;  // [m/s]
inline constexpr double kZeroCelsius = 273.15;       // [K]
inline constexpr double kPi = 3.14159265358979323846;

// Spectral radiance B(lambda, T) = 2 h c^2 / lambda^5 / (exp(h c / (lambda k T)) - 1)
// [W / (m^2 sr m)], lambda [m], T [K].
inline double planck_radiance(double lambda, double kelvin) {
  const double x = kPlanck * kLightSpeed / (lambda * kBoltzmann * kelvin);
  return 2.0 * kPlanck * kLightSpeed * kLightSpeed / std::pow(lambda, 5) / std::expm1(x);
}

// The two constants of (2.38) per wavelength, as the shader evaluates it: a / (exp(b / T) - 1).
struct ThesisGlowChannel {
  double a;  // [-] q 8 pi h c / lambda^5 (q absorbs the units)
  double b;  // [K] h c / (k lambda)
};

inline ThesisGlowChannel thesis_glow_channel(double lambda, double q) {
  return {q * 8.0 * kPi * kPlanck * kLightSpeed / std::pow(lambda, 5),
          kPlanck * kLightSpeed / (kBoltzmann * lambda)};
}

// (2.38) channel = q 8 pi h c / lambda^5 / (exp(h c / (k T lambda)) - 1), T [degC].
inline double thesis_glow_2_38(double lambda, double celsius, double q) {
  const ThesisGlowChannel c = thesis_glow_channel(lambda, q);
  return c.a / std::expm1(c.b / (celsius + kZeroCelsius));
}

}  // namespace gs::render

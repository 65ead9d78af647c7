// Glow colour of a black body as a person sees it: Planck's law integrated against the CIE 1931
// 2-degree colour-matching functions -> XYZ, tabulated over temperature on the host once and
// sampled as a 1D texture. The shader sums XYZ along the ray, rolls bright values off towards white
// (cie_glow_display) and converts to linear sRGB (IEC 61966-2-1).
#pragma once

#include <array>
#include <vector>

namespace gs::render {

struct CmfSample {
  double wavelength;  // [nm]
  double x, y, z;     // [-] x-bar, y-bar, z-bar
};

// CIE 1931 standard colorimetric observer, 380-780 nm at 5 nm (81 rows).
const std::array<CmfSample, 81>& cie1931_2deg_5nm();

// X, Y, Z of a black body: sum over the table of B(lambda, T) cmf(lambda) * 5 nm (CIE 015's
// summation rule) [W / (m^2 sr)], T [degC].
std::array<double, 3> blackbody_xyz(double celsius);

// XYZ -> linear sRGB (D65), the IEC 61966-2-1 matrix; out-of-gamut channels stay negative here.
std::array<double, 3> xyz_to_linear_srgb(const std::array<double, 3>& xyz);

// Linear -> sRGB-encoded value in [0, 1] (IEC 61966-2-1 transfer curve), input clamped to [0, 1].
double srgb_encode(double linear);

// Temperature of the first and last texel of the glow table.
inline constexpr double kGlowTableMinCelsius = 400.0;   // [degC] below: far too dim to show
inline constexpr double kGlowTableMaxCelsius = 2000.0;  // [degC]
// Emission is normalised so that Y = 1 at this temperature; `exposure` scales from there.
inline constexpr double kGlowReferenceCelsius = 1000.0;  // [degC]
// At exposure 1, this path through glass at rest at kGlowReferenceCelsius sums to Y = 1 (before the
// roll-off): the 17 mm default body then reads red at 800, orange at 1000, yellow-white at 1500
// degC.
inline constexpr double kGlowReferencePath = 0.04;  // [m]

// `entries` XYZ triples equally spaced from kGlowTableMinCelsius to kGlowTableMaxCelsius, scaled so
// that Y(kGlowReferenceCelsius) = 1.
std::vector<float> cie_glow_table(int entries);

// What the shader does with the summed, exposed XYZ: 1 - exp(-v) on each of X, Y, Z (a saturating
// response, so very hot glass reads yellow-white instead of clipping to pure yellow; linear for
// dim glow), then linear sRGB with negative (out-of-gamut) channels set to 0.
std::array<double, 3> cie_glow_display(const std::array<double, 3>& xyz);

}  // namespace gs::render

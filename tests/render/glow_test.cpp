// Glow colour (render/glow_planck.h, render/glow_cie1931.h): Planck's law, the CIE table's
// integrity, and the colour order of hot glass in both modes: red at 800, orange near 1000,
// yellow-white at 1500 degC.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/glow_cie1931.h"
#include "render/glow_planck.h"

namespace gs::render {
namespace {

// Hue angle [deg] of a linear RGB colour (0 red, 60 yellow).
double hue(const std::array<double, 3>& c) {
  const double mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]});
  if (mx == mn) return 0;
  if (mx == c[0]) return std::fmod(60.0 * (c[1] - c[2]) / (mx - mn) + 360.0, 360.0);
  if (mx == c[1]) return 60.0 * (c[2] - c[0]) / (mx - mn) + 120.0;
  return 60.0 * (c[0] - c[1]) / (mx - mn) + 240.0;
}

// The displayed (sRGB-encoded) colour of `path` metres of glass at `celsius`, as the shader makes
// it.
std::array<double, 3> cie_on_screen(double celsius, double exposure, double path) {
  const std::array<double, 3> xyz = blackbody_xyz(celsius);
  const double y_ref = blackbody_xyz(kGlowReferenceCelsius)[1];
  const double scale = exposure * path / kGlowReferencePath / y_ref;
  std::array<double, 3> c = cie_glow_display({xyz[0] * scale, xyz[1] * scale, xyz[2] * scale});
  for (double& v : c) v = srgb_encode(v);
  return c;
}

TEST(Glow, PlanckPeaksAtWiensWavelength) {
  const double kelvin = 1773.15;
  const double peak = 2.897771955e-3 / kelvin;  // [m] Wien's displacement law
  EXPECT_GT(planck_radiance(peak, kelvin), planck_radiance(0.98 * peak, kelvin));
  EXPECT_GT(planck_radiance(peak, kelvin), planck_radiance(1.02 * peak, kelvin));
  // Rayleigh-Jeans limit far in the infrared: B -> 2 c k T / lambda^4.
  const double lambda = 1.0;  // [m]
  EXPECT_NEAR(planck_radiance(lambda, kelvin) / (2 * kLightSpeed * kBoltzmann * kelvin), 1.0, 1e-4);
}

TEST(Glow, ThesisFormulaDividesByTheExponential) {
  // (2.38) is u = (4 pi / c) B, the spectral energy density, times q.
  const double q = 0.0005, lambda = 700e-9;
  EXPECT_NEAR(thesis_glow_2_38(lambda, 1000, q) /
                  (q * 4 * kPi / kLightSpeed * planck_radiance(lambda, 1273.15)),
              1.0, 1e-12);
  EXPECT_GT(thesis_glow_2_38(lambda, 1500, q), thesis_glow_2_38(lambda, 1000, q));
}

TEST(Glow, CieTableIsTheEqualEnergyObserver) {
  // The three functions have equal sums (illuminant E sits at x = y = 1/3), 21.3714 at 5 nm.
  double sx = 0, sy = 0, sz = 0;
  for (const CmfSample& s : cie1931_2deg_5nm()) {
    sx += s.x;
    sy += s.y;
    sz += s.z;
  }
  EXPECT_NEAR(sy, 21.3714, 2e-4);
  EXPECT_NEAR(sx / sy, 1.0, 1e-4);
  EXPECT_NEAR(sz / sy, 1.0, 1e-4);
  EXPECT_EQ(cie1931_2deg_5nm().front().wavelength, 380);
  EXPECT_EQ(cie1931_2deg_5nm().back().wavelength, 780);
}

TEST(Glow, CieBlackbodyChromaticityMatchesThePlanckianLocus) {
  // Illuminant A is a 2856 K black body: x = 0.44757, y = 0.40745 (CIE 015:2004 Table T.3).
  const std::array<double, 3> xyz = blackbody_xyz(2856 - kZeroCelsius);
  const double sum = xyz[0] + xyz[1] + xyz[2];
  EXPECT_NEAR(xyz[0] / sum, 0.44757, 5e-4);
  EXPECT_NEAR(xyz[1] / sum, 0.40745, 5e-4);
}

TEST(Glow, CieColourOrderRedOrangeYellowWhite) {
  // At the default exposure, through the 17 mm of the default body.
  const auto c8 = cie_on_screen(800, 1.0, 0.017), c10 = cie_on_screen(1000, 1.0, 0.017),
             c15 = cie_on_screen(1500, 1.0, 0.017);
  EXPECT_GT(c8[0], 0.2) << "800 degC glows";
  EXPECT_LT(hue(c8), 15.0) << "800 degC reads red";
  EXPECT_GT(hue(c10), 15.0) << "1000 degC reads orange";
  EXPECT_LT(hue(c10), 45.0) << "1000 degC reads orange";
  for (double v : c15) EXPECT_GT(v, 0.75) << "1500 degC reads yellow-white";
  EXPECT_GE(c15[0], c15[1]);
  EXPECT_GE(c15[1], c15[2]);
  // Dim enough to stay linear: green and blue gain on red as the glass heats.
  auto linear = [](double celsius) {
    const std::array<double, 3> xyz = blackbody_xyz(celsius);
    const double s = 1e-3 / xyz[1];
    return cie_glow_display({xyz[0] * s, xyz[1] * s, xyz[2] * s});
  };
  const auto l8 = linear(800), l10 = linear(1000), l15 = linear(1500);
  EXPECT_LT(l8[1] / l8[0], l10[1] / l10[0]);
  EXPECT_LT(l10[1] / l10[0], l15[1] / l15[0]);
}

TEST(Glow, CieTableIsNormalisedAtTheReferenceTemperature) {
  const std::vector<float> table = cie_glow_table(1601);  // 1 degC per entry from 400 degC
  EXPECT_NEAR(table[3 * 600 + 1], 1.0, 1e-6) << "Y(1000 degC) = 1";
  EXPECT_GT(table[3 * 1100 + 1], 100.0) << "1500 degC is two orders brighter";
  EXPECT_LT(table[3 * 0 + 1], 1e-6) << "400 degC is black";
}

TEST(Glow, ThesisColourOrderRedOrangeYellow) {
  const double q = 0.0005;
  auto rgb = [&](double celsius) {
    return std::array<double, 3>{thesis_glow_2_38(700e-9, celsius, q),
                                 thesis_glow_2_38(546.1e-9, celsius, q),
                                 thesis_glow_2_38(435.8e-9, celsius, q)};
  };
  const auto c8 = rgb(800), c10 = rgb(1000), c15 = rgb(1500);
  EXPECT_LT(hue(c8), hue(c10));
  EXPECT_LT(hue(c10), hue(c15));
  EXPECT_LT(c8[1] / c8[0], 0.1);
  EXPECT_LT(c10[1] / c10[0], c15[1] / c15[0]);
  EXPECT_LT(c10[2] / c10[0], c15[2] / c15[0]);
}

}  // namespace
}  // namespace gs::render

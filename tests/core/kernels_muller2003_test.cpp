#include "core/kernels_muller2003.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace gs {
namespace {

constexpr double kH = 2.0e-3;

// 4 pi int_0^h W(r) r^2 dr by the midpoint rule.
double ball_integral(const std::function<double(double)>& w) {
  const int steps = 200000;
  double sum = 0;
  for (int k = 0; k < steps; ++k) {
    const double r = (k + 0.5) * kH / steps;
    sum += w(r) * r * r;
  }
  return 4 * std::numbers::pi * sum * kH / steps;
}

TEST(Kernels, IntegrateToOne) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(kH);
  EXPECT_NEAR(ball_integral([&](double r) { return poly6(k, r * r); }), 1.0, 1e-6);
  EXPECT_NEAR(ball_integral([&](double r) { return spiky(k, r); }), 1.0, 1e-6);
  EXPECT_NEAR(ball_integral([&](double r) { return viscosity_kernel(k, r); }), 1.0, 1e-6);
}

TEST(Kernels, ZeroOutsideSupportAndNonNegative) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(kH);
  for (double q : {0.01, 0.3, 0.7, 0.999}) {
    EXPECT_GT(poly6(k, q * q * kH * kH), 0.0);
    EXPECT_GT(spiky(k, q * kH), 0.0);
    EXPECT_GT(viscosity_kernel(k, q * kH), 0.0);
    EXPECT_GT(viscosity_laplacian(k, q * kH), 0.0);
  }
  EXPECT_EQ(poly6(k, kH * kH), 0.0);
  EXPECT_EQ(spiky(k, kH), 0.0);
  EXPECT_EQ(viscosity_kernel(k, 1.5 * kH), 0.0);
  EXPECT_EQ(poly6_laplacian(k, 1.01 * kH * kH), 0.0);
}

// Central differences of W(|r|) at r_vec against the analytic gradient factor * r_vec.
void expect_gradient(const std::function<double(double)>& w,
                     const std::function<double(double)>& g) {
  const double e = 1e-9;
  const double points[3][3] = {
      {0.3e-3, 0.2e-3, -0.5e-3}, {1.1e-3, -0.7e-3, 0.4e-3}, {-0.1e-3, 0.05e-3, 1.8e-3}};
  for (const double* r : points) {
    auto at = [&](double x, double y, double z) { return w(std::sqrt(x * x + y * y + z * z)); };
    const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double f = g(len);
    const double fd[3] = {(at(r[0] + e, r[1], r[2]) - at(r[0] - e, r[1], r[2])) / (2 * e),
                          (at(r[0], r[1] + e, r[2]) - at(r[0], r[1] - e, r[2])) / (2 * e),
                          (at(r[0], r[1], r[2] + e) - at(r[0], r[1], r[2] - e)) / (2 * e)};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f * r[c], fd[c], 1e-6 * std::abs(fd[c]) + 1e-3);
    // The true gradient points toward the centre (the thesis prints the opposite sign).
    EXPECT_LT(f, 0.0);
  }
}

TEST(Kernels, GradientsMatchFiniteDifferences) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(kH);
  expect_gradient([&](double r) { return poly6(k, r * r); },
                  [&](double r) { return poly6_grad_factor(k, r * r); });
  expect_gradient([&](double r) { return spiky(k, r); },
                  [&](double r) { return spiky_grad_factor(k, r); });
}

// 7-point finite-difference Laplacian of W(|r|).
double fd_laplacian(const std::function<double(double)>& w, double x, double y, double z) {
  const double e = 1e-6;
  auto at = [&](double a, double b, double c) { return w(std::sqrt(a * a + b * b + c * c)); };
  return (at(x + e, y, z) + at(x - e, y, z) + at(x, y + e, z) + at(x, y - e, z) + at(x, y, z + e) +
          at(x, y, z - e) - 6 * at(x, y, z)) /
         (e * e);
}

TEST(Kernels, LaplaciansMatchFiniteDifferences) {
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(kH);
  for (double q : {0.15, 0.4, 0.6, 0.85}) {
    const double x = q * kH * 0.6, y = q * kH * 0.64, z = q * kH * 0.48;  // |r| = q h
    const double r = std::sqrt(x * x + y * y + z * z);
    const double p6 = fd_laplacian([&](double s) { return poly6(k, s * s); }, x, y, z);
    EXPECT_NEAR(poly6_laplacian(k, r * r), p6, 1e-4 * std::abs(p6) + 1e3);
    const double vl = fd_laplacian([&](double s) { return viscosity_kernel(k, s); }, x, y, z);
    // The 1/r term of W_visc makes its finite differences coarser.
    EXPECT_NEAR(viscosity_laplacian(k, r), vl, 1e-3 * std::abs(vl));
  }
}

}  // namespace
}  // namespace gs

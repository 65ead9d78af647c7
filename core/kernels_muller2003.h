// Smoothing kernels of M. Mueller, D. Charypar, M. Gross, "Particle-Based Fluid Simulation for
// Interactive Applications", SCA 2003 (SPEC.md 2.4-2.10). Coefficients are precomputed once because
// h is constant. The thesis prints the gradients with the wrong sign and a wrong poly6 Laplacian;
// these are the true derivatives (tests/core/kernels_muller2003_test.cpp checks them numerically).
// Gradients are returned as a scalar factor g with grad W(r_vec) = g * r_vec. The kernels of the
// neighbour passes take r as V: Real, or on the CPU a GCC vector of lanes (the ternaries then
// select per lane, and each lane rounds exactly as the scalar code).
#pragma once

#include <cmath>

#include "core/gs_hd.h"

namespace gs {

template <typename Real>
struct KernelCoeffs {
  Real h = 0;           // [m] support radius
  Real h2 = 0;          // [m^2]
  Real poly6 = 0;       // 315 / (64 pi h^9)
  Real poly6_grad = 0;  // -945 / (32 pi h^9)
  Real spiky = 0;       // 15 / (pi h^6)
  Real spiky_grad = 0;  // -45 / (pi h^6)
  Real visc = 0;        // 15 / (2 pi h^3)
  Real visc_lap = 0;    // 45 / (pi h^6)
};

template <typename Real>
KernelCoeffs<Real> make_kernel_coeffs(double h) {
  const double pi = 3.14159265358979323846;
  const double h3 = h * h * h, h6 = h3 * h3, h9 = h6 * h3;
  KernelCoeffs<Real> k;
  k.h = static_cast<Real>(h);
  k.h2 = static_cast<Real>(h * h);
  k.poly6 = static_cast<Real>(315.0 / (64.0 * pi * h9));
  k.poly6_grad = static_cast<Real>(-945.0 / (32.0 * pi * h9));
  k.spiky = static_cast<Real>(15.0 / (pi * h6));
  k.spiky_grad = static_cast<Real>(-45.0 / (pi * h6));
  k.visc = static_cast<Real>(15.0 / (2.0 * pi * h3));
  k.visc_lap = static_cast<Real>(45.0 / (pi * h6));
  return k;
}

// (2.4) W_poly6 = 315/(64 pi h^9) (h^2 - r^2)^3, r2 = |r|^2 < h^2.
template <typename Real, typename V>
GS_HD GS_INLINE V poly6(const KernelCoeffs<Real>& k, V r2) {
  const V d = k.h2 - r2;
  return r2 < k.h2 ? k.poly6 * d * d * d : V{};
}

// (2.5, sign fixed) grad W_poly6 = -945/(32 pi h^9) (h^2 - r^2)^2 r_vec.
template <typename Real, typename V>
GS_HD GS_INLINE V poly6_grad_factor(const KernelCoeffs<Real>& k, V r2) {
  const V d = k.h2 - r2;
  return r2 < k.h2 ? k.poly6_grad * d * d : V{};
}

// (2.6, corrected) lap W_poly6 = -945/(32 pi h^9) (h^2 - r^2) (3 h^2 - 7 r^2).
template <typename Real, typename V>
GS_HD GS_INLINE V poly6_laplacian(const KernelCoeffs<Real>& k, V r2) {
  return r2 < k.h2 ? k.poly6_grad * (k.h2 - r2) * (Real(3) * k.h2 - Real(7) * r2) : V{};
}

// (2.7) W_spiky = 15/(pi h^6) (h - r)^3.
template <typename Real>
GS_HD GS_INLINE Real spiky(const KernelCoeffs<Real>& k, Real r) {
  const Real d = k.h - r;
  return r < k.h ? k.spiky * d * d * d : Real(0);
}

// (2.8, sign fixed) grad W_spiky = -45/(pi h^6) (h - r)^2 r_vec / r; zero at r = 0 by symmetry.
template <typename Real, typename V>
GS_HD GS_INLINE V spiky_grad_factor(const KernelCoeffs<Real>& k, V r) {
  const V d = k.h - r;
  return (r < k.h && r > Real(0)) ? k.spiky_grad * d * d / r : V{};
}

// (2.9) W_visc = 15/(2 pi h^3) (-r^3/(2h^3) + r^2/h^2 + h/(2r) - 1), r > 0.
template <typename Real>
GS_HD GS_INLINE Real viscosity_kernel(const KernelCoeffs<Real>& k, Real r) {
  if (!(r < k.h) || !(r > Real(0))) return Real(0);
  const Real q = r / k.h;
  return k.visc * (-q * q * q / Real(2) + q * q + Real(1) / (Real(2) * q) - Real(1));
}

// (2.10) lap W_visc = 45/(pi h^6) (h - r).
template <typename Real, typename V>
GS_HD GS_INLINE V viscosity_laplacian(const KernelCoeffs<Real>& k, V r) {
  return r < k.h ? k.visc_lap * (k.h - r) : V{};
}

}  // namespace gs

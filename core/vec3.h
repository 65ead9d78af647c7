// A three-component vector for per-particle physics, usable on host and device. Real may also be a
// GCC vector type (the CPU force pass holds one lane per particle), hence the value-initialisation.
#pragma once

#include <cmath>

#include "core/gs_hd.h"

namespace gs {

template <typename Real>
struct Vec3 {
  Real x{}, y{}, z{};

  // Defaulted: host and device already (nvcc warns that GS_HD would be ignored here).
  constexpr Vec3() = default;
  GS_HD constexpr Vec3(Real x_, Real y_, Real z_) : x(x_), y(y_), z(z_) {}

  GS_HD Vec3& operator+=(const Vec3& o) {
    x += o.x; y += o.y; z += o.z;
    return *this;
  }
  GS_HD Vec3& operator-=(const Vec3& o) {
    x -= o.x; y -= o.y; z -= o.z;
    return *this;
  }
  GS_HD Vec3& operator*=(Real s) {
    x *= s; y *= s; z *= s;
    return *this;
  }
};

template <typename Real>
GS_HD GS_INLINE Vec3<Real> operator+(Vec3<Real> a, const Vec3<Real>& b) { return a += b; }
template <typename Real>
GS_HD GS_INLINE Vec3<Real> operator-(Vec3<Real> a, const Vec3<Real>& b) { return a -= b; }
template <typename Real>
GS_HD GS_INLINE Vec3<Real> operator-(const Vec3<Real>& a) { return {-a.x, -a.y, -a.z}; }
template <typename Real>
GS_HD GS_INLINE Vec3<Real> operator*(Vec3<Real> a, Real s) { return a *= s; }
template <typename Real>
GS_HD GS_INLINE Vec3<Real> operator*(Real s, Vec3<Real> a) { return a *= s; }
template <typename Real>
GS_HD GS_INLINE Real dot(const Vec3<Real>& a, const Vec3<Real>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename Real>
GS_HD GS_INLINE Vec3<Real> cross(const Vec3<Real>& a, const Vec3<Real>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename Real>
GS_HD GS_INLINE Real length_squared(const Vec3<Real>& a) { return dot(a, a); }
template <typename Real>
GS_HD GS_INLINE Real length(const Vec3<Real>& a) { return std::sqrt(dot(a, a)); }

// Three per-particle arrays, one per component.
template <typename S>
struct Vec3Field {
  S* x = nullptr;  // (n)
  S* y = nullptr;  // (n)
  S* z = nullptr;  // (n)
  GS_HD Vec3<S> get(int i) const { return {x[i], y[i], z[i]}; }
  GS_HD void set(int i, const Vec3<S>& v) const {
    x[i] = v.x;
    y[i] = v.y;
    z[i] = v.z;
  }
};

using Vec3d = Vec3<double>;
using Vec3f = Vec3<float>;

}  // namespace gs

#include "io/falcon/falcon_kinematics_stamper1997.h"

#include <cmath>

namespace gs::falcon {
namespace {

constexpr double kTwoPi = 2 * 3.14159265358979323846;
constexpr double kRadiansPerTick = kTwoPi / (kTicksPerMotorTurn * kGearRatio);

// One leg's frame coordinates and the terms of its closure equation g at (p, theta1).
struct Leg {
  double u, v, w;     // [m] p in the leg frame
  double cphi, sphi;  // [-] leg frame rotation
  double k;           // [m] K(v) = d + e + b sin(theta3)
  double dk_dv;       // [-]
  bool reachable;     // |cos theta3| < 1
};

Leg leg_at(const Geometry& g, const Vec3d& p, int i) {
  Leg leg;
  leg.cphi = std::cos(g.phi[i]);
  leg.sphi = std::sin(g.phi[i]);
  leg.u = leg.cphi * p.x + leg.sphi * p.y - g.r;
  leg.v = -leg.sphi * p.x + leg.cphi * p.y - g.s;
  leg.w = p.z;
  const double cos3 = (leg.v + g.f) / g.b;
  leg.reachable = std::abs(cos3) < 1;
  const double sin3 = leg.reachable ? std::sqrt(1 - cos3 * cos3) : 0;
  leg.k = g.d + g.e + g.b * sin3;
  leg.dk_dv = leg.reachable ? -cos3 / sin3 : 0;
  return leg;
}

double closure(const Geometry& g, const Leg& leg, double theta1) {
  const double du = leg.u + g.c - g.a * std::cos(theta1);
  const double dw = leg.w - g.a * std::sin(theta1);
  return du * du + dw * dw - leg.k * leg.k;
}

// dg/dp (device frame) and dg/dtheta1 of one leg.
void closure_gradient(const Geometry& g, const Leg& leg, double theta1, double* dg_dp,
                      double* dg_dtheta) {
  const double gu = 2 * (leg.u + g.c - g.a * std::cos(theta1));
  const double gv = -2 * leg.k * leg.dk_dv;
  const double gw = 2 * (leg.w - g.a * std::sin(theta1));
  dg_dp[0] = gu * leg.cphi - gv * leg.sphi;
  dg_dp[1] = gu * leg.sphi + gv * leg.cphi;
  dg_dp[2] = gw;
  *dg_dtheta = 2 * g.a * ((leg.u + g.c) * std::sin(theta1) - leg.w * std::cos(theta1));
}

// Arm angle of one leg: (U - a cos t)^2 + (w - a sin t)^2 = K^2 is U cos t + w sin t = C, so
// t = atan2(w, U) - acos(C / rho); the minus root is the elbow-out pose the Falcon is built in.
bool leg_angle(const Geometry& g, const Leg& leg, double* theta1) {
  if (!leg.reachable) return false;
  const double big_u = leg.u + g.c;
  const double rho = std::hypot(big_u, leg.w);
  const double c = (big_u * big_u + leg.w * leg.w + g.a * g.a - leg.k * leg.k) / (2 * g.a);
  if (rho <= 0 || std::abs(c) > rho) return false;
  *theta1 = std::atan2(leg.w, big_u) - std::acos(c / rho);
  return true;
}

}  // namespace

double encoder_to_angle(int ticks) {
  return ticks * kRadiansPerTick + kEncoderZeroAngle;
}

int angle_to_encoder(double theta1) {
  return static_cast<int>(std::lround((theta1 - kEncoderZeroAngle) / kRadiansPerTick));
}

bool inverse_kinematics(const Geometry& g, const Vec3d& p, Vec3d* theta1) {
  double t[3];
  for (int i = 0; i < 3; ++i)
    if (!leg_angle(g, leg_at(g, p, i), &t[i])) return false;
  *theta1 = {t[0], t[1], t[2]};
  return true;
}

bool invert(const Mat3& m, Mat3* inverse) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (!std::isfinite(det) || det == 0) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      // Cofactor of (j, i) over the determinant: the adjugate formula.
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      (*inverse)[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
    }
  return true;
}

// Sum of squared closure residuals and their gradient rows at x; false when a leg cannot reach.
bool residuals(const Geometry& g, const double* t, const Vec3d& x, double* residual, Mat3* dg_dp) {
  for (int i = 0; i < 3; ++i) {
    const Leg leg = leg_at(g, x, i);
    if (!leg.reachable) return false;
    double unused;
    residual[i] = closure(g, leg, t[i]);
    closure_gradient(g, leg, t[i], (*dg_dp)[i].data(), &unused);
  }
  return true;
}

bool forward_kinematics(const Geometry& g, const Vec3d& theta1, const Vec3d& guess, Vec3d* p) {
  const double t[3] = {theta1.x, theta1.y, theta1.z};
  Vec3d x = guess;
  double residual[3];
  Mat3 dg_dp;
  if (!residuals(g, t, x, residual, &dg_dp)) return false;
  for (int iteration = 0; iteration < 30; ++iteration) {
    Mat3 inverse;
    if (!invert(dg_dp, &inverse)) return false;
    Vec3d step = {
        inverse[0][0] * residual[0] + inverse[0][1] * residual[1] + inverse[0][2] * residual[2],
        inverse[1][0] * residual[0] + inverse[1][1] * residual[1] + inverse[1][2] * residual[2],
        inverse[2][0] * residual[0] + inverse[2][1] * residual[1] + inverse[2][2] * residual[2]};
    const double before =
        residual[0] * residual[0] + residual[1] * residual[1] + residual[2] * residual[2];
    // Backtrack so that a far guess neither leaves a leg's reach nor grows the residual.
    for (int halving = 0;; ++halving) {
      if (halving == 20) return false;
      if (residuals(g, t, x - step, residual, &dg_dp) &&
          residual[0] * residual[0] + residual[1] * residual[1] + residual[2] * residual[2] <=
              before)
        break;
      step *= 0.5;
    }
    x -= step;
    if (length(step) < 1e-12) {
      *p = x;
      return true;
    }
  }
  return false;
}

bool joint_jacobian(const Geometry& g, const Vec3d& p, Mat3* dtheta_dp) {
  Vec3d theta1;
  if (!inverse_kinematics(g, p, &theta1)) return false;
  const double t[3] = {theta1.x, theta1.y, theta1.z};
  for (int i = 0; i < 3; ++i) {
    double dg_dp[3], dg_dtheta;
    closure_gradient(g, leg_at(g, p, i), t[i], dg_dp, &dg_dtheta);
    if (dg_dtheta == 0) return false;
    for (int j = 0; j < 3; ++j) (*dtheta_dp)[i][j] = -dg_dp[j] / dg_dtheta;
  }
  return true;
}

bool position_jacobian(const Geometry& g, const Vec3d& p, Mat3* dp_dtheta) {
  Mat3 dtheta_dp;
  return joint_jacobian(g, p, &dtheta_dp) && invert(dtheta_dp, dp_dtheta);
}

}  // namespace gs::falcon

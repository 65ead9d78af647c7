// Novint Falcon delta kinematics after R. E. Stamper, "A Three Degree of Freedom Parallel
// Manipulator with Only Translational Degrees of Freedom", PhD thesis, University of Maryland, 1997
// (ISR PhD 97-4). Geometry constants are the Falcon measurements published with libnifalcon
// (FalconGeometry.h, Ouellet/Machulis); the equations below are derived here from the leg geometry.
//
// Each leg i lives in a frame (u, v, w) turned by phi_i about the device z axis and offset by
// (r, s): u = cos(phi) x + sin(phi) y - r, v = -sin(phi) x + cos(phi) y - s, w = z.
// The motor turns the upper arm (length a) by theta1 in the u-w plane; the parallelogram shin
// (length b) leaves that plane by theta3, with cos(theta3) = (v + f) / b. Closing the leg gives
//   g_i(x, theta1) = (u + c - a cos theta1)^2 + (w - a sin theta1)^2 - K(v)^2 = 0,
//   K(v) = d + e + b sin theta3,
// which is the whole model: inverse kinematics solves it for theta1, forward kinematics for x.
#pragma once

#include <array>
#include <cstdint>

#include "core/vec3.h"

namespace gs::falcon {

using Mat3 = std::array<std::array<double, 3>, 3>;  // row-major

struct Geometry {
  double a = 0.060;     // [m] upper arm: motor axis to knee
  double b = 0.1025;    // [m] shin parallelogram side
  double c = 0.01443;   // [m] shin joint to effector centre, u component
  double d = 0.01125;   // [m] shin to effector joint
  double e = 0.01125;   // [m] knee to shin joint
  double f = -0.025;    // [m] shin joint to effector centre, v component
  double r = 0.0400;    // [m] frame origin to leg base, u component
  double s = -0.02309;  // [m] frame origin to leg base, v component
  std::array<double, 3> phi = {1.8325957145940461, -0.2617993877991494,
                               -2.3561944901923448};  // [rad] legs at 105, -15, -135 deg
};

// Encoder: a 320-slot wheel read in quadrature (1280 ticks per motor turn) on a 14.25 mm shaft
// driving a 110 mm capstan drum, so the arm turns 0.01425 / 0.110 of a motor turn; tick 0 sits
// at an arm angle of 35 degrees (libnifalcon).
inline constexpr double kTicksPerMotorTurn = 4 * 320;  // [ticks]
inline constexpr double kGearRatio = 0.110 / 0.01425;  // [-] motor turns per arm turn
inline constexpr double kEncoderZeroAngle = 35.0 * 3.14159265358979323846 / 180.0;  // [rad]

// Arm angle theta1 [rad] of an encoder reading and back (rounded to the nearest tick).
double encoder_to_angle(int ticks);
int angle_to_encoder(double theta1);

// The kinematic frame is libnifalcon's: x to the user's right, y up, z along the device's axis
// toward the user (the legs at 105, -15 and -135 degrees about z put motor 1 on top; libnifalcon's
// examples pull the grip "all the way out" to z > 0.170 m). The device frame of logs and of the
// driver is that frame moved by libnifalcon's workspace origin
// (FalconKinematicStamper::getWorkspaceOrigin, z = 0.150 m).
inline constexpr Vec3d kWorkspaceOrigin = {0.0, 0.0, 0.150};  // [m] kinematic frame

// The travel of the grip, device frame: x and y within 5 cm of the axis; z from 9 cm in to 3 cm out
// of the origin, kinematic z 0.060..0.180 m, the range over which the kinematics are regular on
// the axis (tested). The delta's reach narrows toward both ends, so the box's far corners cannot be
// reached; the log reader and the live driver accept no point outside the box.
struct Workspace {
  Vec3d min = {-0.05, -0.05, -0.09};  // [m] device frame
  Vec3d max = {0.05, 0.05, 0.03};     // [m] device frame
  bool contains(const Vec3d& p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
           p.z <= max.z;
  }
};

inline Vec3d device_to_kinematic(const Vec3d& device) {
  return device + kWorkspaceOrigin;
}
inline Vec3d kinematic_to_device(const Vec3d& kinematic) {
  return kinematic - kWorkspaceOrigin;
}

// Arm angles [rad] of the three legs at kinematic-frame position p [m]. False when p is out of
// reach.
bool inverse_kinematics(const Geometry& g, const Vec3d& p, Vec3d* theta1);

// Position [m] with arm angles theta1 [rad], by Newton's method on g_i from `guess`; false when
// it does not converge to 1e-12 m within 30 (damped) iterations.
bool forward_kinematics(const Geometry& g, const Vec3d& theta1, const Vec3d& guess, Vec3d* p);

// d theta1_i / d p_j [rad/m] at p: the implicit-function derivative -(dg/dp) / (dg/dtheta1).
bool joint_jacobian(const Geometry& g, const Vec3d& p, Mat3* dtheta_dp);

// d p_i / d theta1_j [m/rad] at p, the inverse of joint_jacobian: the Jacobian whose transpose
// turns a force at the effector into arm torques (virtual work: tau = J^T F).
bool position_jacobian(const Geometry& g, const Vec3d& p, Mat3* dp_dtheta);

bool invert(const Mat3& m, Mat3* inverse);

}  // namespace gs::falcon

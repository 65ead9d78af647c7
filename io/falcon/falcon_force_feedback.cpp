#include "io/falcon/falcon_force_feedback.h"

#include <algorithm>
#include <cmath>

namespace gs::falcon {

Vec3d feedback_force(const SceneMapping& mapping, const Vec3d& grip_reaction) {
  Vec3d f = mapping.vector_to_device(grip_reaction) * mapping.spec.force_scale;
  const double magnitude = length(f);
  if (magnitude > mapping.spec.max_force) f *= mapping.spec.max_force / magnitude;
  return f;
}

bool arm_torques(const Geometry& g, const Vec3d& kinematic_position, const Vec3d& force,
                 Vec3d* torque) {
  Mat3 j;
  if (!position_jacobian(g, kinematic_position, &j)) return false;
  *torque = {j[0][0] * force.x + j[1][0] * force.y + j[2][0] * force.z,
             j[0][1] * force.x + j[1][1] * force.y + j[2][1] * force.z,
             j[0][2] * force.x + j[1][2] * force.y + j[2][2] * force.z};
  return true;
}

std::array<std::int16_t, 3> motor_commands(const Vec3d& torque) {
  double counts[3] = {-torque.x * kMotorCountsPerNewtonMetre,
                      -torque.y * kMotorCountsPerNewtonMetre,
                      -torque.z * kMotorCountsPerNewtonMetre};
  const double largest = std::max({std::abs(counts[0]), std::abs(counts[1]), std::abs(counts[2])});
  const double scale = largest > kMaxMotorCommand ? kMaxMotorCommand / largest : 1.0;
  std::array<std::int16_t, 3> out;
  for (int i = 0; i < 3; ++i) out[i] = static_cast<std::int16_t>(std::lround(counts[i] * scale));
  return out;
}

}  // namespace gs::falcon

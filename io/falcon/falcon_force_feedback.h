// Force feedback (off unless asked): the pull of the gripped glass, felt in the hand. The
// simulation reports the grip reaction (StepStats::grip_reaction: minus the sum of the tool and
// attraction forces on the gripped particles, scene frame, N); the hand feels it scaled by
// FalconSpec::force_scale, turned back into the device frame and clamped to
// FalconSpec::max_force. Arm torques are tau = J^T F with J = d p / d theta1 (virtual work), sent
// as motor counts.
#pragma once

#include <array>
#include <cstdint>

#include "io/falcon/falcon_driver.h"
#include "io/falcon/falcon_kinematics_stamper1997.h"

namespace gs::falcon {

// libnifalcon's empirical scale from arm torque to the firmware's motor field; its sign (a
// positive count drives theta1 down) is the firmware's.
inline constexpr double kMotorCountsPerNewtonMetre = 10000;
// Our ceiling per motor: well inside int16 and, with the Jacobian over the workspace, above what
// max_force needs; a conservative choice, not a published limit.
inline constexpr int kMaxMotorCommand = 4096;

// The force [N, device frame] the device should push the hand with, for a grip reaction [N, scene].
Vec3d feedback_force(const SceneMapping& mapping, const Vec3d& grip_reaction);

// Arm torques [N m] for a device-frame force at a kinematic-frame position; false out of reach.
bool arm_torques(const Geometry& g, const Vec3d& kinematic_position, const Vec3d& force,
                 Vec3d* torque);

// Motor counts for the torques; all three scale down together when one would pass
// kMaxMotorCommand, so the force keeps its direction.
std::array<std::int16_t, 3> motor_commands(const Vec3d& torque);

}  // namespace gs::falcon

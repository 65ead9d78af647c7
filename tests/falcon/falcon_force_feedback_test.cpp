#include "io/falcon/falcon_force_feedback.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gs::falcon {
namespace {

TEST(FalconForceFeedback, HandFeelsTheGripReactionTurnedBackScaledAndClamped) {
  FalconSpec spec;
  spec.rotation_deg = {0, 0, 90};
  spec.force_scale = 2;
  spec.max_force = 4;
  const SceneMapping m(spec);
  // The glass holds the tweezers back: down (-z scene) and along -y scene, which is device -x.
  const Vec3d f = feedback_force(m, {0, -0.5, -1});
  EXPECT_NEAR(f.x, -1, 1e-12);
  EXPECT_NEAR(f.y, 0, 1e-12);
  EXPECT_NEAR(f.z, -2, 1e-12);
  const Vec3d big = feedback_force(m, {0, 0, -100});
  EXPECT_NEAR(length(big), 4, 1e-12);
  EXPECT_NEAR(big.z, -4, 1e-12);
}

TEST(FalconForceFeedback, TorquesDoTheSameVirtualWorkAsTheForce) {
  const Geometry g;
  for (const Vec3d& d : {Vec3d{0, 0, 0}, Vec3d{0.03, -0.02, 0.01}, Vec3d{-0.04, 0.04, -0.03}}) {
    const Vec3d p = device_to_kinematic(d);
    const Vec3d force = {1.5, -0.5, 2};
    Vec3d torque, theta, theta2;
    ASSERT_TRUE(arm_torques(g, p, force, &torque));
    // tau . dtheta = F . dp for a small move dp.
    const Vec3d dp = {2e-7, -1e-7, 3e-7};
    ASSERT_TRUE(inverse_kinematics(g, p, &theta));
    ASSERT_TRUE(inverse_kinematics(g, p + dp, &theta2));
    EXPECT_NEAR(dot(torque, theta2 - theta), dot(force, dp), 1e-3 * std::abs(dot(force, dp)));
  }
}

TEST(FalconForceFeedback, MotorCommandsScaleTogetherUnderTheCeiling) {
  const auto small = motor_commands({0.1, -0.05, 0});
  EXPECT_EQ(small[0], -1000);
  EXPECT_EQ(small[1], 500);
  EXPECT_EQ(small[2], 0);
  const auto big = motor_commands({2, -1, 0.5});
  EXPECT_EQ(big[0], -kMaxMotorCommand);
  EXPECT_EQ(big[1], kMaxMotorCommand / 2);
  EXPECT_EQ(big[2], -kMaxMotorCommand / 4);
}

}  // namespace
}  // namespace gs::falcon

#include "io/falcon/falcon_kinematics_stamper1997.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gs::falcon {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Every point of an n^3 grid over the workspace that the delta reaches, in the kinematic frame.
template <typename Fn>
void for_workspace_grid(int n, Fn fn) {
  const Workspace box;
  const Geometry g;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3d d = {box.min.x + (box.max.x - box.min.x) * i / (n - 1),
                         box.min.y + (box.max.y - box.min.y) * j / (n - 1),
                         box.min.z + (box.max.z - box.min.z) * k / (n - 1)};
        Vec3d theta;
        if (inverse_kinematics(g, device_to_kinematic(d), &theta)) fn(device_to_kinematic(d));
      }
}

// Whether the delta reaches kinematic-frame point p.
bool reachable(const Geometry& g, const Vec3d& p) {
  Vec3d theta;
  return inverse_kinematics(g, p, &theta);
}

TEST(FalconKinematics, InverseThenForwardRoundTripsWhereverTheWorkspaceIsReached) {
  const Geometry g;
  double worst = 0;
  int points = 0;
  for_workspace_grid(11, [&](const Vec3d& p) {
    Vec3d theta, back;
    ASSERT_TRUE(inverse_kinematics(g, p, &theta));
    // From the axis at the same depth, not a nearby guess: the solver must find its own way.
    ASSERT_TRUE(forward_kinematics(g, theta, {0, 0, p.z}, &back))
        << p.x << " " << p.y << " " << p.z;
    worst = std::fmax(worst, length(back - p));
    ++points;
  });
  // Most of the box; only its far corners lie beyond the delta's reach.
  EXPECT_GT(points, 1000);
  EXPECT_LT(worst, 1e-6);
}

TEST(FalconKinematics, TheAxisIsReachedOverTheWholeTravelAndTheMiddleOverTheWholeWidth) {
  const Geometry g;
  const Workspace box;
  // libnifalcon's origin and its examples' "all the way out" (z > 0.170 m) are inside the travel.
  EXPECT_TRUE(box.contains(kinematic_to_device(kWorkspaceOrigin)));
  EXPECT_TRUE(box.contains(kinematic_to_device({0, 0, 0.171})));
  for (int k = 0; k <= 24; ++k) {
    const double z = box.min.z + (box.max.z - box.min.z) * k / 24;
    EXPECT_TRUE(reachable(g, device_to_kinematic({0, 0, z}))) << z;
  }
  // Kinematic z 0.065..0.150: the full +-5 cm in x and y.
  for (const double z : {0.065, 0.1, 0.150})
    for (const double x : {-0.05, 0.05})
      for (const double y : {-0.05, 0.05}) EXPECT_TRUE(reachable(g, {x, y, z})) << x << y << z;
  // Just beyond the travel the kinematics give out: the box is the regular range, no smaller.
  EXPECT_FALSE(reachable(g, {0, 0, 0.055}));
  EXPECT_FALSE(reachable(g, {0, 0, 0.190}));
}

TEST(FalconKinematics, ThreeFoldSymmetricOnTheAxis) {
  const Geometry g;
  Vec3d theta;
  ASSERT_TRUE(inverse_kinematics(g, kWorkspaceOrigin, &theta));
  EXPECT_NEAR(theta.x, theta.y, 1e-12);
  EXPECT_NEAR(theta.x, theta.z, 1e-12);
  // Pulling the effector out raises all three arms.
  Vec3d higher;
  ASSERT_TRUE(inverse_kinematics(g, kWorkspaceOrigin + Vec3d{0, 0, 0.01}, &higher));
  EXPECT_GT(higher.x, theta.x);
}

TEST(FalconKinematics, JointJacobianMatchesFiniteDifferencesOfInverse) {
  const Geometry g;
  const double h = 1e-6;
  double worst = 0;
  for_workspace_grid(5, [&](const Vec3d& p) {
    Mat3 j;
    ASSERT_TRUE(joint_jacobian(g, p, &j));
    const Vec3d axes[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
    for (int c = 0; c < 3; ++c) {
      Vec3d plus, minus;
      ASSERT_TRUE(inverse_kinematics(g, p + axes[c], &plus));
      ASSERT_TRUE(inverse_kinematics(g, p - axes[c], &minus));
      const Vec3d fd = (plus - minus) * (1 / (2 * h));
      const double col[3] = {fd.x, fd.y, fd.z};
      for (int r = 0; r < 3; ++r)
        worst = std::fmax(worst, std::abs(col[r] - j[r][c]) / (1 + std::abs(j[r][c])));
    }
  });
  // Near the ends of the travel (kinematic z 0.06 and 0.18) the inverse bends sharply, and the
  // central difference's truncation error reaches ~2e-6 there.
  EXPECT_LT(worst, 1e-5);
}

TEST(FalconKinematics, PositionJacobianMatchesFiniteDifferencesOfForward) {
  const Geometry g;
  const double h = 1e-7;
  double worst = 0;
  for_workspace_grid(5, [&](const Vec3d& p) {
    Mat3 j;
    Vec3d theta;
    ASSERT_TRUE(position_jacobian(g, p, &j));
    ASSERT_TRUE(inverse_kinematics(g, p, &theta));
    const Vec3d axes[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
    for (int c = 0; c < 3; ++c) {
      Vec3d plus, minus;
      ASSERT_TRUE(forward_kinematics(g, theta + axes[c], p, &plus));
      ASSERT_TRUE(forward_kinematics(g, theta - axes[c], p, &minus));
      const Vec3d fd = (plus - minus) * (1 / (2 * h));
      const double col[3] = {fd.x, fd.y, fd.z};
      for (int r = 0; r < 3; ++r)
        worst = std::fmax(worst, std::abs(col[r] - j[r][c]) / (0.01 + std::abs(j[r][c])));
    }
  });
  EXPECT_LT(worst, 1e-5);
}

TEST(FalconKinematics, EncoderTicksFollowTheCapstanGearing) {
  EXPECT_NEAR(encoder_to_angle(0), 35 * kPi / 180, 1e-12);
  // One arm turn is 1280 ticks per motor turn times 110 / 14.25 motor turns.
  const double ticks_per_arm_turn = 1280 * 0.110 / 0.01425;
  EXPECT_NEAR(encoder_to_angle(1000) - encoder_to_angle(0), 2 * kPi * 1000 / ticks_per_arm_turn,
              1e-12);
  for (int ticks : {-20000, -1, 0, 1, 777, 20000})
    EXPECT_EQ(angle_to_encoder(encoder_to_angle(ticks)), ticks);
}

TEST(FalconKinematics, PointsOutOfReachAreRefused) {
  const Geometry g;
  Vec3d theta;
  EXPECT_FALSE(inverse_kinematics(g, {0, 0, 0.4}, &theta));
  EXPECT_FALSE(inverse_kinematics(g, {0.3, 0, 0.1}, &theta));
}

}  // namespace
}  // namespace gs::falcon

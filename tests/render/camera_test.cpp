// Keyframe interpolation of camera and light (render/camera.cpp).
#include <gtest/gtest.h>

#include <limits>

#include "render/renderer.h"

namespace gs::render {
namespace {

TEST(Camera, InterpolatesLinearlyBetweenKeyframesAndHoldsOutside) {
  CameraSpec spec;
  spec.keyframes = {{1.0, {0, -0.1, 0}, {0, 0, 0}}, {3.0, {0.1, -0.1, 0.02}, {0, 0, 0.04}}};
  const CameraKeyframe mid = camera_at(spec, 2.5);
  EXPECT_DOUBLE_EQ(mid.time, 2.5);
  EXPECT_NEAR(mid.position.x, 0.075, 1e-15);
  EXPECT_NEAR(mid.position.z, 0.015, 1e-15);
  EXPECT_NEAR(mid.target.z, 0.03, 1e-15);
  EXPECT_DOUBLE_EQ(camera_at(spec, 0.0).position.x, 0.0);
  EXPECT_DOUBLE_EQ(camera_at(spec, 9.0).position.x, 0.1);
}

TEST(Camera, LightFollowsItsKeyframes) {
  LightSpec spec;
  spec.keyframes = {{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {2.0, {1, 1, 0}}};
  EXPECT_NEAR(light_at(spec, 0.25).position.x, 0.25, 1e-15);
  EXPECT_NEAR(light_at(spec, 1.5).position.x, 1.0, 1e-15);
  EXPECT_NEAR(light_at(spec, 1.5).position.y, 0.5, 1e-15);
}

// A damaged dump can carry a NaN frame time; the search between keyframes must not run off the end.
TEST(Camera, NanTimeTakesTheFirstKeyframe) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CameraSpec one;
  one.keyframes = {{1.0, {0, -0.1, 0}, {0, 0, 0}}};
  EXPECT_DOUBLE_EQ(camera_at(one, nan).position.y, -0.1);
  LightSpec two;
  two.keyframes = {{0.0, {0.5, 0, 0}}, {1.0, {1, 0, 0}}};
  EXPECT_DOUBLE_EQ(light_at(two, nan).position.x, 0.5);
}

}  // namespace
}  // namespace gs::render

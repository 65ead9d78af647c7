#include "io/falcon/falcon_driver.h"

#include <gtest/gtest.h>

namespace gs::falcon {
namespace {

FalconLog log_of(std::vector<FalconSample> samples) {
  FalconLog log;
  log.path = "test";
  log.samples = std::move(samples);
  return log;
}

FalconSample sample(double t, Vec3d p, std::uint8_t buttons, FalconMode mode) {
  FalconSample s;
  s.time = t;
  s.position = p;
  s.buttons = buttons;
  s.mode = mode;
  return s;
}

void expect_near(const Vec3d& a, const Vec3d& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(FalconMapping, ScalesRotatesAndOffsetsIntoTheScene) {
  FalconSpec spec;
  spec.scale = 0.5;
  spec.offset = {1, 2, 3};
  spec.rotation_deg = {0, 0, 90};
  const SceneMapping m(spec);
  // Device +x turns to scene +y under a quarter turn about z.
  expect_near(m.to_scene({0.02, 0, 0}), {1, 2.01, 3}, 1e-12);
  expect_near(m.vector_to_device({0, 1, 0}), {1, 0, 0}, 1e-12);
  // x first, then y: device y -> scene z (about x), then z stays z (about y by 0).
  spec.rotation_deg = {90, 0, 0};
  expect_near(SceneMapping(spec).to_scene({0, 0.02, 0}), {1, 2, 3.01}, 1e-12);
  spec.rotation_deg = {90, 90, 0};
  expect_near(SceneMapping(spec).to_scene({0, 0.02, 0}), {1.01, 2, 3}, 1e-12);
}

TEST(FalconMapping, TheDefaultRotationTurnsLibnifalconsAxesIntoTheScenes) {
  // Device y is up and z toward the user (libnifalcon); the scene has z up and its camera on -y.
  const SceneMapping m{FalconSpec{}};
  expect_near(m.to_scene({0, 0.04, 0}) - m.to_scene({0, 0, 0}), {0, 0, 0.01}, 1e-12);
  expect_near(m.to_scene({0, 0, 0.04}) - m.to_scene({0, 0, 0}), {0, -0.01, 0}, 1e-12);
  expect_near(m.to_scene({0.04, 0, 0}) - m.to_scene({0, 0, 0}), {0.01, 0, 0}, 1e-12);
}

TEST(FalconDriver, InterpolatesPositionsAndHoldsButtonsAndMode) {
  FalconSpec spec;
  spec.scale = 1;
  spec.offset = {0, 0, 0};
  spec.rotation_deg = {0, 0, 0};
  const FalconDriver d(log_of({sample(0.0, {0, 0, 0}, 0, FalconMode::kPull),
                               sample(1.0, {0.01, 0, -0.02}, 1, FalconMode::kPull),
                               sample(2.0, {0.01, 0.01, 0}, 0, FalconMode::kHeat)}),
                       spec);
  expect_near(d.at(0.25).tweezers[0].position, {0.0025, 0, -0.005}, 1e-15);
  EXPECT_FALSE(d.at(0.99).tweezers[0].grip);
  EXPECT_TRUE(d.at(1.0).tweezers[0].grip);
  EXPECT_TRUE(d.at(1.5).tweezers[0].grip);
  expect_near(d.at(1.5).tweezers[0].position, {0.01, 0.005, -0.01}, 1e-15);
  // Heat mode: the burner at the device point, the tweezers open.
  EXPECT_TRUE(d.at(2.0).burners[0].heat);
  EXPECT_FALSE(d.at(2.0).tweezers[0].grip);
  // Before the first sample and after the last, the nearest end holds.
  expect_near(d.at(-1).tweezers[0].position, {0, 0, 0}, 0);
  expect_near(d.at(5).burners[0].position, {0.01, 0.01, 0}, 0);
  EXPECT_DOUBLE_EQ(d.duration(), 2.0);
}

TEST(FalconDriver, GripsOnlyWithTheGripButtonInPullMode) {
  FalconSpec spec;
  spec.grip_button = 2;
  spec.tweezers_radius = 2e-3;
  spec.burner_radius = 4e-3;
  spec.burner_temperature = 1400;
  const SceneMapping m(spec);
  EXPECT_TRUE(commands_for(m, {}, 0x4, FalconMode::kPull).tweezers[0].grip);
  EXPECT_FALSE(commands_for(m, {}, 0x1, FalconMode::kPull).tweezers[0].grip);
  EXPECT_FALSE(commands_for(m, {}, 0x4, FalconMode::kHeat).tweezers[0].grip);
  const ToolCommands heat = commands_for(m, {}, 0, FalconMode::kHeat);
  EXPECT_TRUE(heat.burners[0].heat);
  EXPECT_DOUBLE_EQ(heat.burners[0].radius, 4e-3);
  EXPECT_DOUBLE_EQ(heat.burners[0].temperature, 1400);
  EXPECT_DOUBLE_EQ(heat.tweezers[0].radius, 2e-3);
  EXPECT_FALSE(commands_for(m, {}, 0x4, FalconMode::kPull).burners[0].heat);
}

TEST(FalconDriver, ModeButtonFlipsOnPressOnly) {
  ModeToggle t(1);
  EXPECT_EQ(t.update(0), FalconMode::kPull);
  EXPECT_EQ(t.update(0x2), FalconMode::kHeat);
  EXPECT_EQ(t.update(0x3), FalconMode::kHeat);  // still held
  EXPECT_EQ(t.update(0x1), FalconMode::kHeat);  // released
  EXPECT_EQ(t.update(0x2), FalconMode::kPull);
}

}  // namespace
}  // namespace gs::falcon

// Frames (render/renderer.cpp, render/shaders/raymarch.frag): a body in view covers part of the
// frame, one out of view leaves the background, the glow's colour order on screen, the highlight
// follows the light, and the refined crossing keeps silhouettes where they are when the step
// changes.
#include <gtest/gtest.h>

#include <cmath>

#include "render/glow_cie1931.h"
#include "render/glow_planck.h"
#include "render_test_scene.h"

namespace gs::render {
namespace {

using testing::coverage;
using testing::render_scene;
using testing::Scene;

Scene small_lattice(double celsius) {
  Scene s;
  s.spec.width = s.spec.height = 64;
  s.spec.volume_resolution = 64;
  s.body = lattice_body(16, 1e-3, {0, 0, 0.02}, celsius, celsius);
  return s;
}

std::array<int, 3> centre_rgb(const Image& image) {
  const std::size_t p = 4 * (std::size_t(image.height / 2) * image.width + image.width / 2);
  return {image.rgba[p], image.rgba[p + 1], image.rgba[p + 2]};
}

TEST(RenderFrame, BodyInViewCoversPartOfTheFrame) {
  Scene s = small_lattice(1000);
  s.spec.glow = GlowMode::kOff;
  FrameRenderer renderer(s.spec);
  const Image image = render_scene(renderer, s);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.rgba.size(), 64u * 64u * 4u);
  // A 17 mm cube 80 mm away in a 35 degree view: about a third of the frame's height.
  const double c = coverage(image, {0, 0, 0});
  EXPECT_GT(c, 0.06);
  EXPECT_LT(c, 0.25);
  EXPECT_GT(renderer.last_timings().march_ms, 0.0);
}

TEST(RenderFrame, BodyOutOfViewLeavesOnlyTheBackground) {
  Scene s = small_lattice(1500);
  s.spec.background = {0.2, 0.4, 0.6};
  s.camera.keyframes = {{0.0, {0.0, -0.08, 0.03}, {0.0, -0.16, 0.03}}};  // looking away
  FrameRenderer renderer(s.spec);
  const Image image = render_scene(renderer, s);
  const std::array<int, 3> bg = {51, 102, 153};
  EXPECT_EQ(coverage(image, bg, 1), 0.0);
  for (std::size_t p = 3; p < image.rgba.size(); p += 4) ASSERT_EQ(image.rgba[p], 255);
}

TEST(RenderFrame, NoParticlesGivesTheBackground) {
  Scene s = small_lattice(1000);
  s.spec.background = {0.5, 0.5, 0.5};
  FrameRenderer renderer(s.spec);
  ParticlesView empty = s.body.view();
  empty.count = 0;
  const Image image =
      renderer.render(empty, camera_at(s.camera, 0), s.camera, light_at(s.light, 0), s.light);
  EXPECT_EQ(coverage(image, {128, 128, 128}, 1), 0.0);
}

// Glow alone (no surface light) at one temperature, exposure set so nothing clips.
std::array<int, 3> glow_only(GlowMode mode, double celsius) {
  Scene s = small_lattice(celsius);
  s.spec.glow = mode;
  s.spec.glass_color = {0, 0, 0};
  s.spec.specular = 0;
  if (mode == GlowMode::kCie) {
    const double y = blackbody_xyz(celsius)[1] / blackbody_xyz(kGlowReferenceCelsius)[1];
    s.spec.exposure = 0.25 / y;  // Y about 0.1 through the 17 mm of glass: little roll-off
  } else {
    s.spec.thesis_q = 0.25 / thesis_glow_2_38(700e-9, celsius, 1.0) / s.spec.volume_resolution;
  }
  FrameRenderer renderer(s.spec);
  return centre_rgb(render_scene(renderer, s));
}

void expect_colour_order(GlowMode mode) {
  const std::array<int, 3> c8 = glow_only(mode, 800), c10 = glow_only(mode, 1000),
                           c15 = glow_only(mode, 1500);
  for (const auto& c : {c8, c10, c15}) {
    EXPECT_GT(c[0], 60) << "red channel lit";
    EXPECT_LT(c[0], 250) << "not clipped";
    EXPECT_GE(c[0], c[1]);
    EXPECT_GE(c[1], c[2]);
  }
  EXPECT_LT(double(c8[1]) / c8[0], double(c10[1]) / c10[0]);
  EXPECT_LT(double(c10[1]) / c10[0], double(c15[1]) / c15[0]);
  EXPECT_LE(double(c10[2]) / c10[0], double(c15[2]) / c15[0]);
  EXPECT_LT(double(c8[1]) / c8[0], 0.5) << "800 degC reads red";
}

TEST(RenderFrame, CieGlowColourOrderOnScreen) {
  expect_colour_order(GlowMode::kCie);
}
TEST(RenderFrame, ThesisGlowColourOrderOnScreen) {
  expect_colour_order(GlowMode::kThesis);
}

TEST(RenderFrame, HighlightFollowsTheLight) {
  Scene s = small_lattice(900);
  s.spec.glow = GlowMode::kOff;
  s.spec.glass_color = {0.0, 0.0, 0.0};
  s.light.ambient = 0;
  auto brightest_column = [&](double light_x) {
    s.light.keyframes = {{0.0, {light_x, -0.08, 0.02}}};
    FrameRenderer renderer(s.spec);
    const Image image = render_scene(renderer, s);
    int best = 0, column = -1;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        if (image.rgba[4 * (y * image.width + x)] > best) {
          best = image.rgba[4 * (y * image.width + x)];
          column = x;
        }
    return column;
  };
  EXPECT_LT(brightest_column(-0.05), brightest_column(0.05));
}

TEST(RenderFrame, RefinedCrossingKeepsTheSilhouetteAcrossSteps) {
  Scene s = small_lattice(1000);
  s.body = necked_body(1e-3, {0, 0, 0.006}, 5e-3, 26e-3, 0.4, 1000, 1000);
  s.spec.glow = GlowMode::kOff;
  s.spec.step = 1.5;
  FrameRenderer coarse(s.spec);
  const Image a = render_scene(coarse, s);
  s.spec.step = 0.25;
  FrameRenderer fine(s.spec);
  const Image b = render_scene(fine, s);
  std::size_t differ = 0, covered = 0;
  for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
    const bool in_a = a.rgba[p] + a.rgba[p + 1] + a.rgba[p + 2] > 6;
    const bool in_b = b.rgba[p] + b.rgba[p + 1] + b.rgba[p + 2] > 6;
    covered += in_b;
    differ += in_a != in_b;
  }
  EXPECT_GT(covered, 200u);
  EXPECT_LE(differ, covered / 100) << "silhouette pixels that flip between step 1.5 and 0.25";
}

}  // namespace
}  // namespace gs::render

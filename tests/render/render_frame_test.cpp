// Frames (render/renderer.cpp, render/shaders/raymarch.glsl): a body in view covers part of the
// frame, one out of view leaves the background, the glow's colour order on screen, the highlight
// follows the light, the refined crossing keeps silhouettes where they are when the step
// changes, the compute and fragment marches give the same pixels, and pipelined frames
// (submit/finish) are those of render() in order.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

#include "render/glow_cie1931.h"
#include "render/glow_planck.h"
#include "render_test_scene.h"

namespace gs::render {
namespace {

using testing::coverage;
using testing::necked_body;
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

// The compute march (what frames use where GL 4.3 is, as on Mesa and NVIDIA) and the fragment
// march run the same shader code per pixel: the frames must be the same byte for byte, in either
// glow mode (the march sums every sample) and with glow off (it stops at the surface). A frame
// whose width and height are not multiples of the 8 x 8 work groups checks the edge pixels.
TEST(RenderFrame, ComputeAndFragmentMarchesGiveTheSameFrame) {
  Scene s = small_lattice(1300);
  s.body = necked_body(1e-3, {0, 0, 0.006}, 5e-3, 26e-3, 0.35, 1000, 1400);
  s.spec.width = 101;
  s.spec.height = 83;
  for (const GlowMode mode : {GlowMode::kCie, GlowMode::kThesis, GlowMode::kOff}) {
    s.spec.glow = mode;
    FrameRenderer renderer(s.spec);
    ASSERT_EQ(renderer.march_shader(), MarchShader::kCompute)
        << renderer.gl_renderer() << " offers no GL 4.3 compute shaders";
    const Image compute = render_scene(renderer, s);
    renderer.set_march_shader(MarchShader::kFragment);
    const Image fragment = render_scene(renderer, s);
    const std::array<int, 3> corner = {fragment.rgba[0], fragment.rgba[1], fragment.rgba[2]};
    EXPECT_GT(coverage(fragment, corner), 0.02) << "the body is in view";
    EXPECT_EQ(compute.rgba, fragment.rgba) << "glow mode " << int(mode);
  }
}

// Three frames of one body under three lights, so each frame differs from the others.
std::vector<LightKeyframe> three_lights() {
  return {{0.0, {-0.05, -0.08, 0.02}}, {0.0, {0.0, -0.08, 0.05}}, {0.0, {0.05, -0.08, 0.0}}};
}

TEST(RenderFrame, PipelinedFramesAreTheRenderedOnesInOrder) {
  const Scene s = small_lattice(1200);
  const CameraKeyframe camera = camera_at(s.camera, 0);
  FrameRenderer direct(s.spec);
  std::vector<Image> expected;
  for (const LightKeyframe& light : three_lights())
    expected.push_back(direct.render(s.body.view(), camera, s.camera, light, s.light));
  ASSERT_NE(expected[0].rgba, expected[1].rgba);
  ASSERT_NE(expected[1].rgba, expected[2].rgba);

  FrameRenderer pipelined(s.spec);
  std::vector<Image> got;
  int submitted = 0;
  for (const LightKeyframe& light : three_lights()) {
    std::optional<Image> previous =
        pipelined.submit(s.body.view(), camera, s.camera, light, s.light);
    EXPECT_EQ(previous.has_value(), submitted > 0) << "submit " << submitted;
    ++submitted;
    if (previous) got.push_back(std::move(*previous));
  }
  std::optional<Image> last = pipelined.finish();
  ASSERT_TRUE(last.has_value());
  got.push_back(std::move(*last));
  EXPECT_FALSE(pipelined.finish().has_value()) << "nothing pending after finish()";
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t f = 0; f < got.size(); ++f) {
    EXPECT_EQ(got[f].width, expected[f].width);
    EXPECT_EQ(got[f].height, expected[f].height);
    EXPECT_EQ(got[f].rgba, expected[f].rgba) << "frame " << f << " differs from render()'s";
  }
  EXPECT_GT(pipelined.last_timings().march_gpu_ms, 0.0);
}

// A submit() that throws returns no frame and loses none: the frame before it is still pending.
TEST(RenderFrame, FailedSubmitKeepsThePendingFrame) {
  const Scene s = small_lattice(1200);
  const LightKeyframe light = three_lights()[0];
  const CameraKeyframe camera = camera_at(s.camera, 0);
  FrameRenderer direct(s.spec);
  const Image expected = direct.render(s.body.view(), camera, s.camera, light, s.light);

  FrameRenderer pipelined(s.spec);
  EXPECT_FALSE(pipelined.submit(s.body.view(), camera, s.camera, light, s.light).has_value());
  CameraKeyframe blind = camera;
  blind.target = blind.position;
  EXPECT_THROW(pipelined.submit(s.body.view(), blind, s.camera, light, s.light), InputError);
  try {
    pipelined.render(s.body.view(), camera, s.camera, light, s.light);
    FAIL() << "render() with a frame pending";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(),
                 "render: render() while a submitted frame is pending (finish() it first)");
  }
  std::optional<Image> pending = pipelined.finish();
  ASSERT_TRUE(pending.has_value());
  EXPECT_EQ(pending->rgba, expected.rgba);
}

}  // namespace
}  // namespace gs::render

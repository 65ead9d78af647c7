// Golden frames of synthetic states (label `golden`): the scenes of render_test_scene.cpp drawn by
// Mesa's llvmpipe through EGL surfaceless must match tests/golden/<scene>.png by the metric of
// frame_compare.h (golden_file.h: updating, comparing, failure images); OSMesa must match EGL by
// the same metric. The simulated golden scene is golden_scene_test.cpp. No GL context is a failure,
// never a skip.
#include <gtest/gtest.h>

#include <filesystem>

#include "frame_compare.h"
#include "golden_file.h"
#include "io/png_file.h"
#include "render_test_scene.h"

namespace gs::render {
namespace {

namespace fs = std::filesystem;
using testing::compare_frames;
using testing::FrameDiff;

class GoldenFrames : public ::testing::TestWithParam<testing::Scene> {};

TEST_P(GoldenFrames, MesaEglMatchesTheGolden) {
  const testing::Scene& scene = GetParam();
  FrameRenderer renderer(scene.spec, create_egl_context(EglTarget::kMesaSurfaceless));
  testing::check_golden(scene.name, scene.name, testing::render_scene(renderer, scene), renderer);
}

TEST_P(GoldenFrames, OsmesaMatchesEgl) {
  const testing::Scene& scene = GetParam();
  if (!fs::exists("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8") &&
      !fs::exists("/usr/lib/aarch64-linux-gnu/libOSMesa.so.8"))
    GTEST_SKIP() << "libOSMesa.so.8 (Debian libosmesa6) is not installed";
  Image egl, osmesa;
  {
    FrameRenderer renderer(scene.spec, create_egl_context(EglTarget::kMesaSurfaceless));
    egl = testing::render_scene(renderer, scene);
  }
  {
    FrameRenderer renderer(scene.spec, create_osmesa_context());
    osmesa = testing::render_scene(renderer, scene);
  }
  const FrameDiff d = compare_frames(osmesa.rgba, egl.rgba);
  if (!d.matches()) {
    ADD_FAILURE() << scene.name << " osmesa vs egl: " << d.describe();
    testing::write_failure(scene.name + ".osmesa", osmesa, egl.rgba);
  }
}

// The metric has teeth: a slightly different look (iso 0.5 -> 0.6, a slightly shrunken surface)
// fails against the golden, while EGL vs OSMesa on Mesa are equal (OsmesaMatchesEgl).
TEST(GoldenMetric, CatchesASlightlyChangedLook) {
  testing::Scene scene = testing::golden_scenes()[2];
  const fs::path golden = testing::golden_dir() / (scene.name + ".png");
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run tools/update-goldens";
  scene.spec.iso = 0.6;
  FrameRenderer renderer(scene.spec, create_egl_context(EglTarget::kMesaSurfaceless));
  const Image image = testing::render_scene(renderer, scene);
  const FrameDiff d = compare_frames(image.rgba, read_png(golden.string()).rgba);
  EXPECT_FALSE(d.matches()) << d.describe();
}

TEST(GoldenMetric, ThresholdsCountPixelsAndMeanError) {
  std::vector<std::uint8_t> a(100 * 100 * 4, 100), b = a;
  EXPECT_TRUE(compare_frames(a, b).matches());
  for (int p = 0; p < 50; ++p) b[4 * p] = 100 + testing::kPixelThreshold + 1;  // 0.5% of pixels
  EXPECT_DOUBLE_EQ(compare_frames(a, b).failing_fraction, 0.005);
  EXPECT_TRUE(compare_frames(a, b).matches());
  b[4 * 50] = 200;  // one more failing pixel: 0.51%
  EXPECT_FALSE(compare_frames(a, b).matches());
  std::vector<std::uint8_t> c = a;
  for (auto& v : c) v = 101;  // every channel off by 1: no pixel fails, mean error 1 > 0.5
  EXPECT_EQ(compare_frames(a, c).failing_fraction, 0.0);
  EXPECT_FALSE(compare_frames(a, c).matches());
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenFrames, ::testing::ValuesIn(testing::golden_scenes()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace gs::render

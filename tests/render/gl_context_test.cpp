// GL context providers (render/gl/): the allow-list with its messages, EGL and OSMesa on Mesa, and
// the NVIDIA EGL device where one exists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "render/gl/gl_context.h"
#include "render/renderer.h"

namespace gs::render {
namespace {

TEST(GlChoice, AcceptsTheAllowList) {
  EXPECT_EQ(parse_gl_choice("auto", "--gl"), GlChoice::kAuto);
  EXPECT_EQ(parse_gl_choice("egl", "--gl"), GlChoice::kEgl);
  EXPECT_EQ(parse_gl_choice("osmesa", "--gl"), GlChoice::kOsmesa);
}

TEST(GlChoice, RejectsABadValueNamingItAndTheAllowedOnes) {
  try {
    parse_gl_choice("vulkan", "--gl");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--gl: 'vulkan' is not a GL context provider; allowed: auto, egl, osmesa");
  }
}

TEST(GlChoice, RendererRejectsABadEnvironmentValue) {
  setenv("GLASSSIM_GL", "glx", 1);
  RenderSpec spec;
  spec.width = spec.height = 8;
  try {
    FrameRenderer renderer(spec);
    unsetenv("GLASSSIM_GL");
    FAIL() << "no error";
  } catch (const InputError& e) {
    unsetenv("GLASSSIM_GL");
    EXPECT_STREQ(e.what(),
                 "GLASSSIM_GL: 'glx' is not a GL context provider; allowed: auto, egl, osmesa");
  }
}

TEST(GlChoice, ExplicitChoiceWinsOverTheEnvironment) {
  setenv("GLASSSIM_GL", "osmesa", 1);
  EXPECT_EQ(effective_gl_choice(GlChoice::kEgl), GlChoice::kEgl);
  EXPECT_EQ(effective_gl_choice(GlChoice::kAuto), GlChoice::kOsmesa);
  unsetenv("GLASSSIM_GL");
  EXPECT_EQ(effective_gl_choice(GlChoice::kAuto), GlChoice::kAuto);
}

TEST(GlContext, MesaSurfacelessEglGivesACoreContext) {
  RenderSpec spec;
  spec.width = spec.height = 8;
  FrameRenderer renderer(spec, create_egl_context(EglTarget::kMesaSurfaceless));
  EXPECT_EQ(renderer.gl_provider(), "egl surfaceless");
  EXPECT_FALSE(renderer.gl_renderer().empty());
}

TEST(GlContext, OsmesaLoadedAtRunTimeGivesACoreContext) {
  if (!std::filesystem::exists("/usr/lib/x86_64-linux-gnu/libOSMesa.so.8") &&
      !std::filesystem::exists("/usr/lib/aarch64-linux-gnu/libOSMesa.so.8"))
    GTEST_SKIP() << "libOSMesa.so.8 (Debian libosmesa6) is not installed";
  RenderSpec spec;
  spec.width = spec.height = 8;
  FrameRenderer renderer(spec, create_osmesa_context());
  EXPECT_EQ(renderer.gl_provider(), "osmesa");
  EXPECT_NE(renderer.gl_renderer().find("llvmpipe"), std::string::npos) << renderer.gl_renderer();
}

TEST(GlContext, NvidiaEglDeviceWhenPresent) {
  if (!std::filesystem::exists("/dev/nvidia0")) GTEST_SKIP() << "no NVIDIA device (/dev/nvidia0)";
  RenderSpec spec;
  spec.width = spec.height = 8;
  FrameRenderer renderer(spec, create_egl_context(EglTarget::kDevice));
  EXPECT_NE(renderer.gl_renderer().find("NVIDIA"), std::string::npos) << renderer.gl_renderer();
}

}  // namespace
}  // namespace gs::render

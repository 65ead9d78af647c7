// `glasssim info`: version, build options, and which backends can run right now.
#include <omp.h>

#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "app/version.h"
#include "backends/backends.h"
#include "render/renderer.h"

namespace gs::app {
namespace {

std::string gl_status(GlChoice choice) {
  try {
    RenderSpec spec;
    spec.gl = choice;
    spec.width = spec.height = 8;
    const render::FrameRenderer renderer(spec);
    return "usable (" + renderer.gl_renderer() + ")";
  } catch (const std::exception& e) {
    return std::string("not usable: ") + e.what();
  }
}

int print_info() {
  std::printf("glasssim %s (%s build, %s)\n", kVersion, kBuildType, kCompiler);
  std::printf("backends:\n");
  std::printf("  cpu   usable (OpenMP, %d threads)\n", omp_get_max_threads());
  if (!cuda_built()) {
    std::printf("  cuda  not built (configure with GLASSSIM_CUDA=ON)\n");
  } else {
    const std::string device = cuda_device_name();
    std::printf("  cuda  %s\n", device.empty() ? "built, but no usable CUDA device"
                                               : ("usable (" + device + ")").c_str());
  }
  std::printf("gl contexts for rendering:\n");
  std::printf("  egl     %s\n", gl_status(GlChoice::kEgl).c_str());
  std::printf("  osmesa  %s\n", gl_status(GlChoice::kOsmesa).c_str());
  return 0;
}

}  // namespace

void add_info_command(CLI::App& cli, Command& chosen) {
  CLI::App* info =
      cli.add_subcommand("info", "Version, build options, usable backends and GPU name");
  info->callback([&chosen] { chosen = print_info; });
}

}  // namespace gs::app

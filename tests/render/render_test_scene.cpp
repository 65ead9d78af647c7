#include "render_test_scene.h"

#include <cstdlib>

namespace gs::render::testing {

std::vector<Scene> golden_scenes() {
  std::vector<Scene> scenes(3);
  Scene& lattice = scenes[0];
  lattice.name = "lattice_cooling_cie";
  lattice.spec.width = lattice.spec.height = 160;
  lattice.spec.glow = GlowMode::kCie;
  lattice.spec.glass_color = {0.2, 0.21, 0.23};
  lattice.body = lattice_body(16, 1e-3, {0, 0, 0.02}, 750, 1450);

  Scene& neck = scenes[1];
  neck.name = "necked_pull_thesis";
  neck.spec.width = 128;
  neck.spec.height = 160;
  neck.spec.glow = GlowMode::kThesis;
  neck.spec.glass_color = {0.2, 0.21, 0.23};
  neck.body = necked_body(1e-3, {0, 0, 0.004}, 5e-3, 28e-3, 0.35, 1300, 800);
  neck.camera.keyframes[0] = {0.0, {0.0, -0.09, 0.022}, {0.0, 0.0, 0.018}};

  Scene& lit = scenes[2];
  lit.name = "lattice_moved_light";
  lit.spec.width = lit.spec.height = 160;
  lit.spec.glow = GlowMode::kOff;
  lit.spec.background = {0.05, 0.05, 0.08};
  lit.spec.glass_color = {0.2, 0.21, 0.23};
  lit.body = scenes[0].body;
  lit.light.keyframes[0] = {0.0, {-0.03, -0.09, 0.045}};
  return scenes;
}

Image render_scene(FrameRenderer& renderer, const Scene& scene) {
  return renderer.render(scene.body.view(), camera_at(scene.camera, 0), scene.camera,
                         light_at(scene.light, 0), scene.light);
}

double coverage(const Image& image, const std::array<int, 3>& background, int tolerance) {
  std::size_t covered = 0;
  const std::size_t pixels = image.rgba.size() / 4;
  for (std::size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(image.rgba[4 * p + c]) - background[c]) > tolerance) {
        ++covered;
        break;
      }
  return double(covered) / double(pixels);
}

}  // namespace gs::render::testing

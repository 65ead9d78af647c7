#include "render_test_scene.h"

#include <cmath>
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

SyntheticBody necked_body(double spacing, Vec3d base, double radius, double height,
                          double neck_fraction, double neck_celsius, double end_celsius) {
  SyntheticBody b;
  b.spacing = spacing;
  b.support_radius = 2.0 * spacing;
  const int layers = static_cast<int>(std::floor(height / spacing)) + 1;
  const int across = static_cast<int>(std::floor(radius / spacing));
  const double width = 0.18 * height;  // [m] length of the neck
  for (int k = 0; k < layers; ++k) {
    const double z = k * spacing;
    const double u = (z - 0.5 * height) / width;
    const double r = radius * (1.0 - (1.0 - neck_fraction) * std::exp(-u * u));
    const double celsius = end_celsius + (neck_celsius - end_celsius) * std::exp(-0.5 * u * u);
    for (int j = -across; j <= across; ++j)
      for (int i = -across; i <= across; ++i)
        if (std::hypot(i * spacing, j * spacing) <= r) {
          const Vec3d p = base + Vec3d{i * spacing, j * spacing, z};
          b.position.insert(b.position.end(), {float(p.x), float(p.y), float(p.z)});
          b.temperature.push_back(float(celsius));
        }
  }
  return b;
}

}  // namespace gs::render::testing

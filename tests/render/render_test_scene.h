// Shared set-up of the tests that draw: settings, the scenes the goldens use, and how a context is
// made (a failure to get one fails the test, never skips it).
#pragma once

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/synthetic_body.h"

namespace gs::render::testing {

struct Scene {
  std::string name;
  RenderSpec spec;
  SyntheticBody body;
  CameraSpec camera;
  LightSpec light;
};

// Test names and failure messages show the scene's name, not its bytes.
inline void PrintTo(const Scene& scene, std::ostream* os) {
  *os << scene.name;
}

// The golden scenes: a 16^3 lattice cooling from the top (cie glow), a necked column hot at the
// neck (thesis glow), and the lattice with glow off under a moved light.
std::vector<Scene> golden_scenes();

// A vertical column (radius `radius`, `height` long, base at `base`) necked at mid-height to
// `neck_fraction` of its radius, as a pull leaves it; hottest (`neck_celsius`) at the neck, cooling
// to `end_celsius` at both ends.
SyntheticBody necked_body(double spacing, Vec3d base, double radius, double height,
                          double neck_fraction, double neck_celsius, double end_celsius);

Image render_scene(FrameRenderer& renderer, const Scene& scene);

// Fraction of pixels that differ from `background` (RGB, 8-bit) by more than `tolerance`.
double coverage(const Image& image, const std::array<int, 3>& background, int tolerance = 2);

}  // namespace gs::render::testing

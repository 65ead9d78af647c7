// Deterministic particle states for the render benchmark, which the render tests and golden frames
// draw too (tests/render/render_test_scene.h adds the necked column they also use).
#pragma once

#include <vector>

#include "core/vec3.h"
#include "render/renderer.h"

namespace gs::render {

struct SyntheticBody {
  std::vector<float> position;     // [m] (count * 3) xyz interleaved
  std::vector<float> temperature;  // [degC] (count)
  double spacing = 0;              // [m]
  double support_radius = 0;       // [m] h = 2 spacing, the simulation's default ratio
  ParticlesView view() const;
};

// An n^3 lattice centred on `center`, temperature linear in z from `bottom` to `top` [degC].
SyntheticBody lattice_body(int n, double spacing, Vec3d center, double bottom, double top);

}  // namespace gs::render

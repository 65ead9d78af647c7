// Deterministic particle states for render tests, golden frames and the render benchmark, until
// states from the real cooling and pull scenes replace them in the goldens.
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

// A vertical column (radius `radius`, `height` long, base at `base`) necked at mid-height to
// `neck_fraction` of its radius, as a pull leaves it; hottest (`neck_celsius`) at the neck, cooling
// to `end_celsius` at both ends.
SyntheticBody necked_body(double spacing, Vec3d base, double radius, double height,
                          double neck_fraction, double neck_celsius, double end_celsius);

}  // namespace gs::render

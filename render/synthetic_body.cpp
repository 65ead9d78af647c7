#include "render/synthetic_body.h"

#include <cmath>

namespace gs::render {

ParticlesView SyntheticBody::view() const {
  return {static_cast<int>(temperature.size()), position.data(), temperature.data(), support_radius,
          spacing};
}

namespace {

void add(SyntheticBody& b, const Vec3d& p, double celsius) {
  b.position.insert(b.position.end(), {float(p.x), float(p.y), float(p.z)});
  b.temperature.push_back(float(celsius));
}

}  // namespace

SyntheticBody lattice_body(int n, double spacing, Vec3d center, double bottom, double top) {
  SyntheticBody b;
  b.spacing = spacing;
  b.support_radius = 2.0 * spacing;
  const double half = 0.5 * (n - 1) * spacing;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double f = n > 1 ? double(k) / (n - 1) : 0.0;
        add(b, center + Vec3d{i * spacing - half, j * spacing - half, k * spacing - half},
            bottom + f * (top - bottom));
      }
  return b;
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
        if (std::hypot(i * spacing, j * spacing) <= r)
          add(b, base + Vec3d{i * spacing, j * spacing, z}, celsius);
  }
  return b;
}

}  // namespace gs::render

#include "render/synthetic_body.h"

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

}  // namespace gs::render

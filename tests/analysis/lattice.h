// Test bodies for the metrics: a cube lattice as a BodyCloud at rest density.
#pragma once

#include "analysis/body_cloud.h"

namespace gs::analysis::test {

// n^3 particles at spacing s, the lattice's lowest corner at `corner`, h = 2 s, each of volume s^3,
// at temperature t0 + gradient . x.
inline BodyCloud cube(int n, double s, Vec3d corner = {}, double t0 = 1000, Vec3d gradient = {}) {
  BodyCloud c;
  c.spacing = s;
  c.h = 2 * s;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Vec3d p = corner + Vec3d{x * s, y * s, z * s};
        c.position.push_back(p);
        c.volume.push_back(s * s * s);
        c.temperature.push_back(t0 + gradient.x * p.x + gradient.y * p.y + gradient.z * p.z);
      }
  return c;
}

}  // namespace gs::analysis::test

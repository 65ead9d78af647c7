// The rows of a body (core/body_rows.cpp) against the lattice visited point by point, as the
// bodies were built before rows: the same particles in the same order, the same count and extent,
// exactly, for randomised shapes, sizes, axes and centres (a fixed seed), many of them with lattice
// points on the surface to within rounding, where inside_shape alone decides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/body_shapes.h"

namespace gs {
namespace {

// The body's points, one by one over its whole candidate lattice.
std::vector<std::array<int, 3>> point_by_point(const BodySpec& b) {
  const BodyLattice l = body_lattice(b);
  const bool all = b.shape == BodyShape::kCube || b.shape == BodyShape::kBox;
  std::vector<std::array<int, 3>> points;
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy)
      for (int ix = 0; ix < l.count[0]; ++ix)
        if (all || inside_shape(b, lattice_offset(b, l, ix, iy, iz)))
          points.push_back({ix, iy, iz});
  return points;
}

// A length of about k spacings: on the lattice, a rounding away from it, or where a lattice point
// at distance sqrt(m) spacings sits on the slack of the inside test.
double about(std::mt19937_64& rng, double s, int k_max) {
  std::uniform_int_distribution<int> k(1, k_max), kind(0, 4);
  std::uniform_real_distribution<double> frac(0, 1);
  const int n = k(rng);
  switch (kind(rng)) {
    case 0:
      return n * s;
    case 1:
      return std::sqrt(double(n * n + k(rng))) * s;
    case 2:
      return std::sqrt(double(n * n + k(rng)) / (1 + kBodySlack)) * s;
    case 3:
      return n * s / (1 + kBodySlack);
    default:
      return (n + frac(rng)) * s;
  }
}

Vec3d random_axis(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 3), which(0, 2);
  std::uniform_real_distribution<double> u(-1, 1);
  const double tiny[] = {1e-9, 1e-13, 3e-5};
  Vec3d a{0, 0, 0};
  double* c[] = {&a.x, &a.y, &a.z};
  const int main = which(rng);
  switch (kind(rng)) {
    case 0:  // along a lattice axis, of any length and sign
      *c[main] = u(rng) < 0 ? -2.5 : 1;
      break;
    case 1:  // a hair off a lattice axis
      *c[main] = 1;
      *c[(main + 1) % 3] = tiny[which(rng)];
      break;
    case 2:  // a lattice diagonal
      a = {1, u(rng) < 0 ? -1.0 : 1.0, which(rng) == 0 ? 0.0 : 1.0};
      break;
    default:
      a = {u(rng), u(rng), u(rng) + 1e-3};
      break;
  }
  return a;
}

BodySpec random_body(std::mt19937_64& rng) {
  const BodyShape shapes[] = {BodyShape::kBox, BodyShape::kSphere, BodyShape::kEllipsoid,
                              BodyShape::kRod, BodyShape::kTube};
  std::uniform_real_distribution<double> u(-1, 1);
  const double spacings[] = {1e-3, 0.37e-3, 0.1};
  BodySpec b;
  b.shape = shapes[std::uniform_int_distribution<int>(0, 4)(rng)];
  b.spacing = spacings[std::uniform_int_distribution<int>(0, 2)(rng)];
  const double s = b.spacing;
  b.center = {u(rng) * 100 * s, u(rng) * 100 * s, 0.05 + u(rng) * 100 * s};
  b.size = {about(rng, s, 12), about(rng, s, 12), about(rng, s, 12)};
  b.radius = about(rng, s, 9);
  b.radii = {about(rng, s, 9), about(rng, s, 9), about(rng, s, 9)};
  b.length = 2 * about(rng, s, 8);
  b.axis = random_axis(rng);
  b.wall = std::min(about(rng, s, 4), 0.8 * b.radius);
  return b;
}

TEST(BodyRows, TheSameParticlesCountAndExtentAsPointByPoint) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(-1, 1);
  long long tested_inside = 0, tested_outside = 0;
  for (int k = 0; k < 600; ++k) {
    const BodySpec b = random_body(rng);
    const std::string what = std::string(shape_name(b.shape)) + " " + std::to_string(k);
    const std::vector<std::array<int, 3>> expected = point_by_point(b);
    std::vector<std::array<int, 3>> got;
    const BodyLattice l = body_lattice(b);
    for_each_body_point(b, [&](const Vec3d& d, const std::array<int, 3>& i) {
      const Vec3d e = lattice_offset(b, l, i[0], i[1], i[2]);
      ASSERT_TRUE(d.x == e.x && d.y == e.y && d.z == e.z) << what;
      got.push_back(i);
    });
    ASSERT_EQ(got, expected) << what;
    ASSERT_EQ(body_particle_count(b), static_cast<long long>(expected.size())) << what;
    const double inf = std::numeric_limits<double>::infinity();
    Vec3d lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (const auto& i : expected) {
      const Vec3d d = lattice_offset(b, l, i[0], i[1], i[2]);
      lo = {std::min(lo.x, d.x), std::min(lo.y, d.y), std::min(lo.z, d.z)};
      hi = {std::max(hi.x, d.x), std::max(hi.y, d.y), std::max(hi.z, d.z)};
    }
    const BodyExtent e = body_extent(b);
    const Vec3d elo = b.center + lo, ehi = b.center + hi;
    ASSERT_TRUE(e.lo.x == elo.x && e.lo.y == elo.y && e.lo.z == elo.z) << what;
    ASSERT_TRUE(e.hi.x == ehi.x && e.hi.y == ehi.y && e.hi.z == ehi.z) << what;
    int lowest = l.count[2];
    for (const auto& i : expected) lowest = std::min(lowest, i[2]);
    ASSERT_EQ(lowest_layer(b), lowest) << what;
    // A box of indices, and the points near a box of positions, in the same order as well.
    std::uniform_int_distribution<int> ix(-2, l.count[0] + 1), iy(-2, l.count[1] + 1),
        iz(-2, l.count[2] + 1);
    const BodyIndexBox box{{ix(rng), iy(rng), iz(rng)}, {ix(rng), iy(rng), iz(rng)}};
    std::vector<std::array<int, 3>> in_box, got_in_box;
    for (const auto& i : expected)
      if (i[0] >= box.lo[0] && i[0] <= box.hi[0] && i[1] >= box.lo[1] && i[1] <= box.hi[1] &&
          i[2] >= box.lo[2] && i[2] <= box.hi[2])
        in_box.push_back(i);
    for_each_body_point(
        b, box, [&](const Vec3d&, const std::array<int, 3>& i) { got_in_box.push_back(i); });
    ASSERT_EQ(got_in_box, in_box) << what;
    const Vec3d corner = b.center + Vec3d{u(rng), u(rng), u(rng)} * (5 * b.spacing);
    const Vec3d far = corner + Vec3d{u(rng) + 1, u(rng) + 1, u(rng) + 1} * (2 * b.spacing);
    const BodyIndexBox near = body_indices_near(b, l, corner, far);
    for (const auto& i : expected) {
      const Vec3d r = b.center + lattice_offset(b, l, i[0], i[1], i[2]);
      if (r.x < corner.x - b.spacing || r.x > far.x + b.spacing || r.y < corner.y - b.spacing ||
          r.y > far.y + b.spacing || r.z < corner.z - b.spacing || r.z > far.z + b.spacing)
        continue;
      for (int a = 0; a < 3; ++a)
        ASSERT_TRUE(i[a] >= near.lo[a] && i[a] <= near.hi[a]) << what << " axis " << a;
    }
    // Rows along each axis, and where they leave the decision to inside_shape.
    for (int along = 0; along < 3; ++along) {
      const BodyRows rows(b, along);
      const int next = (along + 1) % 3, last = (along + 2) % 3;
      long long n = 0;
      for (int k = 0; k < l.count[last]; ++k)
        for (int j = 0; j < l.count[next]; ++j) {
          const BodyRow row = rows.row(j, k);
          for (int r = 0; r < row.count; ++r)
            for (int i = row.runs[r].begin; i < row.runs[r].end; ++i) {
              std::array<int, 3> p{};
              p[along] = i;
              p[next] = j;
              p[last] = k;
              const bool in = inside_shape(b, lattice_offset(b, l, p[0], p[1], p[2]));
              ASSERT_TRUE(in || row.runs[r].test) << what << " along " << along;
              n += in ? 1 : 0;
              if (row.runs[r].test) ++(in ? tested_inside : tested_outside);
            }
        }
      ASSERT_EQ(n, static_cast<long long>(expected.size())) << what << " along " << along;
    }
  }
  // The sample reaches the surface's rounding band on both sides, so the exact comparisons above
  // cover the points that only inside_shape can decide.
  EXPECT_GT(tested_inside, 100);
  EXPECT_GT(tested_outside, 100);
}

// A row tests only the points near the surface: a sphere of radius 40 spacings (268,000
// particles) leaves fewer than one point in a hundred to inside_shape.
TEST(BodyRows, OnlyPointsNearTheSurfaceAreTested) {
  BodySpec b;
  b.shape = BodyShape::kSphere;
  b.spacing = 1e-3;
  b.radius = 40.3e-3;
  const BodyRows rows(b);
  const BodyLattice& l = rows.lattice();
  long long tested = 0;
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy) {
      const BodyRow row = rows.row(iy, iz);
      for (int r = 0; r < row.count; ++r)
        if (row.runs[r].test) tested += row.runs[r].end - row.runs[r].begin;
    }
  EXPECT_LT(tested, body_particle_count(b) / 100);
}

}  // namespace
}  // namespace gs

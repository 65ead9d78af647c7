#include "core/neighbor_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "test_cloud.h"

namespace gs {
namespace {

using Pairs = std::set<std::pair<int, int>>;  // (id_i, id_j), ordered, self pairs included

template <typename Real>
Pairs brute_force(const ParticleView<Real>& p, Real h2) {
  Pairs out;
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < p.n; ++j) {
      const Real dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      if (dx * dx + dy * dy + dz * dz < h2) out.insert({p.id[i], p.id[j]});
    }
  return out;
}

template <typename Real, typename Nb>
Pairs visited(const Nb& nb, const ParticleView<Real>& p) {
  Pairs out;
  for (int i = 0; i < p.n; ++i)
    for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real) {
      EXPECT_TRUE(out.insert({p.id[i], p.id[j]}).second) << "pair visited twice";
    });
  return out;
}

template <typename Real>
void expect_exact(const std::vector<Vec3d>& pos, Vec3d lo, Vec3d hi, double h, int capacity) {
  test::TestCloud<Real> cloud(pos, lo, hi, h, capacity);
  const ParticleView<Real> p = cloud.view();
  const Pairs truth = brute_force(p, cloud.neighbors().grid.h2);
  EXPECT_EQ(visited<Real>(cloud.neighbors().grid, p), truth);
  EXPECT_EQ(visited<Real>(cloud.neighbors(), p), truth);
  EXPECT_GT(truth.size(), pos.size());  // not only self pairs
}

TEST(NeighborGrid, RandomCloudMatchesBruteForce) {
  const Vec3d lo{0, 0, 0}, hi{0.01, 0.01, 0.01};
  const auto pos = test::random_cloud(1500, lo, hi, 7);
  expect_exact<float>(pos, lo, hi, 1.0e-3, 64);
  expect_exact<double>(pos, lo, hi, 1.0e-3, 64);
}

TEST(NeighborGrid, ListOverflowFallsBackToGrid) {
  const Vec3d lo{0, 0, 0}, hi{0.01, 0.01, 0.01};
  const auto pos = test::random_cloud(1500, lo, hi, 11);
  expect_exact<float>(pos, lo, hi, 1.0e-3, 3);
}

// Lattice points on cell boundaries, pairs exactly h apart (excluded: r < h is strict), and points
// outside the domain (clamped into border cells).
TEST(NeighborGrid, BoundariesAndExactDistanceH) {
  const double h = 1.0e-3;
  std::vector<Vec3d> pos;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 5; ++k) pos.push_back({i * 0.5 * h, j * 0.5 * h, k * h});
  pos.push_back({-0.3 * h, 0.2 * h, 0.1 * h});
  pos.push_back({4.6 * h, 4.1 * h, 4.9 * h});
  const Vec3d lo{0, 0, 0}, hi{4 * h, 4 * h, 4 * h};
  expect_exact<float>(pos, lo, hi, h, 64);
  expect_exact<double>(pos, lo, hi, h, 64);
  test::TestCloud<double> cloud(pos, lo, hi, h);
  const ParticleView<double> p = cloud.view();
  int at_h = 0;
  for (int i = 0; i < p.n; ++i)
    for_each_neighbor(cloud.neighbors(), p, i,
                      [&](int, double, double, double, double r2) { at_h += r2 >= h * h ? 1 : 0; });
  EXPECT_EQ(at_h, 0);
}

TEST(NeighborGrid, HugeDomainCapsCellCountAndStaysExact) {
  const double h = 1.0e-4;
  const Vec3d lo{0, 0, 0}, hi{1, 1, 1};
  const GridView<double> g = make_grid<double>(lo, hi, h);
  EXPECT_LE(static_cast<long long>(g.cells()), kMaxGridCells);
  EXPECT_LE(g.inv_cell, 1.0 / h);
  std::vector<Vec3d> pos =
      test::random_cloud(800, {0.5, 0.5, 0.5}, {0.5 + 2e-3, 0.5 + 2e-3, 0.5 + 2e-3}, 3);
  expect_exact<double>(pos, lo, hi, h * 4, 64);
}

TEST(NeighborGrid, SortIsByCellThenIdWithGuard) {
  const Vec3d lo{0, 0, 0}, hi{0.01, 0.01, 0.01};
  test::TestCloud<float> cloud(test::random_cloud(3000, lo, hi, 5), lo, hi, 1.0e-3);
  const ParticleView<float> p = cloud.view();
  const GridView<float>& g = cloud.neighbors().grid;
  EXPECT_EQ(g.cell_start[0], 0);
  EXPECT_EQ(g.cell_start[g.cells()], p.n);
  for (int c = 0; c < g.cells(); ++c)
    for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) {
      EXPECT_EQ(cell_index(g, p.x[k], p.y[k], p.z[k]), c);
      if (k > g.cell_start[c]) {
        EXPECT_LT(p.id[k - 1], p.id[k]);
      }
    }
}

}  // namespace
}  // namespace gs

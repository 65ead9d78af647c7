// Shape error between two runs' bodies (docs/accuracy.md): each body is the region where its SPH
// volume fraction phi(x) = sum_j V_j W_poly6(|x - x_j|, h) is at least 1/2. A particle of one run
// outside the other's body is as far from it as from that body's nearest particle; the fields are
// compared on one grid covering both. Independent of particle order and count, so runs at
// different resolutions compare.
#pragma once

#include <array>
#include <vector>

#include "analysis/body_cloud.h"

namespace gs::analysis {

struct ShapeError {
  double hausdorff = 0;      // [m] farthest any particle of either run lies outside the other body
  double mean_distance = 0;  // [m] mean over both runs' particles of that distance (0 inside)
  double fraction_l2 = 0;    // [-] RMS of phi_a - phi_b over the grid nodes inside either body
  double fraction_linf = 0;  // [-] largest |phi_a - phi_b| over the grid
  double grid_spacing = 0;   // [m] the field grid's node spacing
  std::array<int, 3> grid_nodes{};  // [-] nodes along x, y, z
};

inline constexpr long long kMaxShapeGridNodes = 1LL << 23;  // ~100 MB of fields at most

// g = a quarter of the finer lattice spacing, coarsened until the grid has at most
// kMaxShapeGridNodes nodes. Throws InputError when either cloud is empty.
ShapeError shape_error(const BodyCloud& a, const BodyCloud& b);

// The common grid and one body's fields on it, exposed for the tests.
struct ShapeGrid {
  Vec3d lo;                   // [m] node (0, 0, 0)
  double spacing = 0;         // [m]
  std::array<int, 3> dims{};  // [-]
  std::size_t index(int x, int y, int z) const {
    return std::size_t(x) + std::size_t(dims[0]) * (std::size_t(y) + std::size_t(dims[1]) * z);
  }
  std::size_t nodes() const { return std::size_t(dims[0]) * dims[1] * dims[2]; }
};
ShapeGrid common_grid(const BodyCloud& a, const BodyCloud& b);
// phi on the grid's nodes (float: [-] (nodes)).
std::vector<float> volume_fraction(const ShapeGrid& grid, const BodyCloud& cloud);

}  // namespace gs::analysis

#include "analysis/point_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace gs::analysis {

PointGrid::PointGrid(const std::vector<Vec3d>& points, double edge)
    : points_(points), inv_edge_(1.0 / edge), edge2_(edge * edge) {
  for (int j = 0; j < static_cast<int>(points.size()); ++j) {
    const Vec3d& p = points[j];
    const long long c[3] = {cell_of(p.x), cell_of(p.y), cell_of(p.z)};
    cells_[key(c[0], c[1], c[2])].push_back(j);
    for (int a = 0; a < 3; ++a) {
      lo_[a] = j == 0 ? c[a] : std::min(lo_[a], c[a]);
      hi_[a] = j == 0 ? c[a] : std::max(hi_[a], c[a]);
    }
  }
}

// Shells of cells at Chebyshev distance r = 0, 1, 2, ... around x's cell: a point in shell r is
// at least (r - 1) edges away, so the search stops once that exceeds the best distance found.
double PointGrid::nearest2(const Vec3d& x) const {
  double best = std::numeric_limits<double>::infinity();
  if (points_.empty()) return best;
  const long long c[3] = {cell_of(x.x), cell_of(x.y), cell_of(x.z)};
  long long reach = 0;  // shells beyond this hold no point
  for (int a = 0; a < 3; ++a)
    reach = std::max({reach, std::abs(c[a] - lo_[a]), std::abs(c[a] - hi_[a])});
  const double edge = 1.0 / inv_edge_;
  for (long long r = 0; r <= reach; ++r) {
    const double gap = (r - 1) * edge;
    if (r > 1 && gap * gap > best) break;
    for (long long dz = -r; dz <= r; ++dz)
      for (long long dy = -r; dy <= r; ++dy)
        for (long long dx = -r; dx <= r; ++dx) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          const auto found = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (found == cells_.end()) continue;
          for (int j : found->second) {
            const Vec3d d = points_[j] - x;
            best = std::min(best, d.x * d.x + d.y * d.y + d.z * d.z);
          }
        }
  }
  return best;
}

long long PointGrid::cell_of(double v) const {
  return static_cast<long long>(std::floor(v * inv_edge_));
}

// 21 bits a coordinate: cells from -2^20 to 2^20 (a kilometre at a millimetre cell edge).
long long PointGrid::key(long long x, long long y, long long z) {
  constexpr long long mask = (1LL << 21) - 1;
  return ((x & mask) << 42) | ((y & mask) << 21) | (z & mask);
}

}  // namespace gs::analysis

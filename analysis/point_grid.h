// Points binned into cubic cells of one edge, so that the points within that distance of any
// location are found by visiting 27 cells, and the nearest point by growing shells of cells. The
// metrics' one neighbour search: clouds of two runs (any count, any order) and grid nodes are
// looked up in each other.
#pragma once

#include <unordered_map>
#include <vector>

#include "core/vec3.h"

namespace gs::analysis {

class PointGrid {
 public:
  // `edge` [m] > 0: the reach of within().
  PointGrid(const std::vector<Vec3d>& points, double edge);

  // Calls fn(j, r2) for every point j with r2 = |points[j] - x|^2 < edge^2.
  template <typename Fn>
  void within(const Vec3d& x, Fn&& fn) const {
    const long long cx = cell_of(x.x), cy = cell_of(x.y), cz = cell_of(x.z);
    for (long long dz = -1; dz <= 1; ++dz)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dx = -1; dx <= 1; ++dx) {
          const auto found = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (found == cells_.end()) continue;
          for (int j : found->second) {
            const Vec3d d = points_[j] - x;
            const double r2 = d.x * d.x + d.y * d.y + d.z * d.z;
            if (r2 < edge2_) fn(j, r2);
          }
        }
  }

  // Squared distance from x to the nearest point (infinity when there are none).
  double nearest2(const Vec3d& x) const;

 private:
  long long cell_of(double v) const;
  static long long key(long long x, long long y, long long z);

  const std::vector<Vec3d>& points_;
  double inv_edge_, edge2_;
  std::unordered_map<long long, std::vector<int>> cells_;
  long long lo_[3], hi_[3];  // cell index bounds of the points
};

}  // namespace gs::analysis

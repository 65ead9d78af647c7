#include "analysis/body_pieces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "analysis/point_grid.h"

namespace gs::analysis {

int connected_pieces(const std::vector<Vec3d>& position, double link, std::vector<int>* piece_of) {
  const int n = static_cast<int>(position.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const PointGrid grid(position, link);
  for (int i = 0; i < n; ++i)
    grid.within(position[i], [&](int j, double) {
      const int a = find(i), b = find(j);
      if (a != b) parent[a] = b;
    });
  int pieces = 0;
  if (piece_of) piece_of->assign(n, -1);
  std::vector<int> label(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = find(i);
    if (label[r] < 0) label[r] = pieces++;
    if (piece_of) (*piece_of)[i] = label[r];
  }
  return pieces;
}

SplitShape measure_split(const std::vector<Vec3d>& position, double h) {
  std::vector<int> piece;
  SplitShape shape;
  shape.pieces = connected_pieces(position, h, &piece);
  if (shape.pieces == 0) return shape;
  std::vector<int> size(shape.pieces, 0);
  for (int p : piece) ++size[p];
  const int main_piece =
      static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  shape.main_piece_size = size[main_piece];
  const double none = -std::numeric_limits<double>::infinity();
  double axis_top = none, shoulder_top = none;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    if (piece[i] != main_piece) continue;
    const double r = std::hypot(position[i].x, position[i].y), z = position[i].z;
    if (r < 2e-3) axis_top = std::max(axis_top, z);
    if (r > 4e-3 && r < 6e-3) shoulder_top = std::max(shoulder_top, z);
  }
  shape.spike = axis_top == none || shoulder_top == none ? std::numeric_limits<double>::quiet_NaN()
                                                         : axis_top - shoulder_top;
  return shape;
}

}  // namespace gs::analysis

#include "test_cloud.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace gs::test {

std::vector<Vec3d> random_cloud(int n, Vec3d lo, Vec3d hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3d> out(n);
  for (Vec3d& p : out)
    p = {lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng),
         lo.z + (hi.z - lo.z) * u(rng)};
  return out;
}

int connected_pieces(const std::vector<float>& xyz, double h, std::vector<int>* piece_of) {
  const int n = static_cast<int>(xyz.size() / 3);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  Vec3d lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  std::vector<Vec3d> pos(n);
  for (int i = 0; i < n; ++i) {
    pos[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    lo = {std::min(lo.x, pos[i].x), std::min(lo.y, pos[i].y), std::min(lo.z, pos[i].z)};
    hi = {std::max(hi.x, pos[i].x), std::max(hi.y, pos[i].y), std::max(hi.z, pos[i].z)};
  }
  TestCloud<double> cloud(pos, lo, hi + Vec3d{h, h, h}, h);
  const ParticleView<double> p = cloud.view();
  const NeighborView<double>& nb = cloud.neighbors();
  for (int i = 0; i < n; ++i)
    for_each_neighbor(nb, p, i, [&](int j, double, double, double, double) {
      const int a = find(p.id[i]), b = find(p.id[j]);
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

SplitShape measure_split(const std::vector<float>& xyz, double h) {
  std::vector<int> piece;
  SplitShape shape;
  shape.pieces = connected_pieces(xyz, h, &piece);
  std::vector<int> size(shape.pieces, 0);
  for (int p : piece) ++size[p];
  const int main_piece =
      static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  shape.main_piece_size = size[main_piece];
  double axis_top = -1e9, shoulder_top = -1e9;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    if (piece[i] != main_piece) continue;
    const double r = std::hypot(xyz[3 * i], xyz[3 * i + 1]), z = xyz[3 * i + 2];
    if (r < 2e-3) axis_top = std::max(axis_top, z);
    if (r > 4e-3 && r < 6e-3) shoulder_top = std::max(shoulder_top, z);
  }
  shape.spike = axis_top - shoulder_top;
  return shape;
}

}  // namespace gs::test

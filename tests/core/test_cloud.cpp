#include "test_cloud.h"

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

namespace {

std::vector<Vec3d> points_of(const std::vector<float>& xyz) {
  std::vector<Vec3d> p(xyz.size() / 3);
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return p;
}

}  // namespace

int connected_pieces(const std::vector<float>& xyz, double h, std::vector<int>* piece_of) {
  return analysis::connected_pieces(points_of(xyz), h, piece_of);
}

SplitShape measure_split(const std::vector<float>& xyz, double h) {
  return analysis::measure_split(points_of(xyz), h);
}

}  // namespace gs::test

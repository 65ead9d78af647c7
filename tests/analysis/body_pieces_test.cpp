#include "analysis/body_pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "lattice.h"

namespace gs::analysis {
namespace {

TEST(BodyPieces, TwoCubesApartAreTwoPiecesInAnyOrder) {
  const double s = 1e-3;
  std::vector<Vec3d> p = test::cube(4, s).position;
  const std::vector<Vec3d> far = test::cube(3, s, {0, 0, 4 * s + 2 * s}).position;  // gap 3 s > h
  p.insert(p.end(), far.begin(), far.end());
  EXPECT_EQ(connected_pieces(p, 2 * s), 2);
  std::shuffle(p.begin(), p.end(), std::mt19937(3));
  std::vector<int> piece;
  EXPECT_EQ(connected_pieces(p, 2 * s, &piece), 2);
  EXPECT_EQ(std::count(piece.begin(), piece.end(), piece[0]) +
                std::count(piece.begin(), piece.end(), 1 - piece[0]),
            64 + 27);
  // A gap just under the link distance joins them.
  EXPECT_EQ(connected_pieces(p, 3.01 * s), 1);
}

// The spike: the main piece's top within 2 mm of the axis above its top 4-6 mm off it.
TEST(BodyPieces, SpikeStandsAboveTheShoulder) {
  const double s = 1e-3;
  std::vector<Vec3d> p = test::cube(13, s, {-6 * s, -6 * s, 0}).position;  // top at 12 mm
  for (int k = 1; k <= 5; ++k) p.push_back({0, 0, 12 * s + k * s});        // a 5 mm spike
  const SplitShape shape = measure_split(p, 2 * s);
  EXPECT_EQ(shape.pieces, 1);
  EXPECT_EQ(shape.main_piece_size, 13 * 13 * 13 + 5);
  EXPECT_NEAR(shape.spike, 5 * s, 1e-12);
}

}  // namespace
}  // namespace gs::analysis

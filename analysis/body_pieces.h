// Connected pieces of a body and the spike of a pulled one: the definitions the scene tests use
// (tests/core/thesis_scenes_test.cpp) and `glasssim compare` reports (docs/accuracy.md).
#pragma once

#include <vector>

#include "core/vec3.h"

namespace gs::analysis {

// Number of connected pieces when particles closer than `link` are linked (union-find); piece_of
// (optional) gets each particle's piece, numbered in order of first particle.
int connected_pieces(const std::vector<Vec3d>& position, double link,
                     std::vector<int>* piece_of = nullptr);

// A pulled body: its pieces (linked at h), the size of the largest, and how far that piece's
// highest point within 2 mm of the pull axis (x = y = 0) stands above its highest point 4-6 mm off
// the axis (the gather sags, so its original top is no reference).
struct SplitShape {
  int pieces = 0;
  int main_piece_size = 0;
  double spike = 0;  // [m]; NaN when the main piece has no point near the axis or the shoulder
};
SplitShape measure_split(const std::vector<Vec3d>& position, double h);

}  // namespace gs::analysis

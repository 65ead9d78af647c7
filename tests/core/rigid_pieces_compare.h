// The rigid pieces' labelling (core/rigid_pieces_carlson2004.h) of one executor against another's
// on the same n slots, exactly: the counts, each slot's label and border mark, and each piece's
// members in slot order (tests/core/step_lanes_test.cpp, tests/cuda/rigid_pieces_carlson2004_
// parity_test.cpp). Call through ASSERT_NO_FATAL_FAILURE.
#pragma once

#include <gtest/gtest.h>

#include "core/rigid_pieces_carlson2004.h"

namespace gs::test {

// q against the reference r; *members (if given): the members compared, those of every piece.
inline void expect_same_rigid_pieces(const RigidBuffers& q, const RigidBuffers& r, int n,
                                     int* members = nullptr) {
  for (int c = 0; c < 5; ++c) EXPECT_EQ(q.count[c], r.count[c]) << "count " << c;
  int compared = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(q.label[i], r.label[i]) << "slot " << i;
    if (r.label[i] < 0) continue;
    EXPECT_EQ(q.border[i], r.border[i]) << "slot " << i;
    if (r.label[i] != i) continue;
    const int size = r.piece_start[i + 1] - r.piece_start[i];
    ASSERT_EQ(q.piece_start[i + 1] - q.piece_start[i], size) << "piece " << i;
    for (int m = 0; m < size; ++m)
      ASSERT_EQ(q.member[q.piece_start[i] + m], r.member[r.piece_start[i] + m]) << "piece " << i;
    compared += size;
  }
  if (members) *members = compared;
}

}  // namespace gs::test

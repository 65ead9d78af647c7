#include "analysis/shape_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "lattice.h"

namespace gs::analysis {
namespace {

TEST(ShapeError, IdenticalBodiesInAnotherOrderAreZeroApart) {
  const BodyCloud a = test::cube(8, 1e-3);
  BodyCloud b = a;
  std::shuffle(b.position.begin(), b.position.end(), std::mt19937(5));
  const ShapeError e = shape_error(a, b);
  EXPECT_EQ(e.hausdorff, 0.0);
  EXPECT_EQ(e.mean_distance, 0.0);
  EXPECT_LT(e.fraction_l2, 1e-6);  // float sums in another order
  EXPECT_LT(e.fraction_linf, 1e-6);
}

// A translated body's leading particles lie outside the other body, their shift from their own
// former places: the Hausdorff distance is the shift, down to a tenth of the spacing.
TEST(ShapeError, TranslatedBodyIsItsShiftAway) {
  const double s = 1e-3;
  const BodyCloud a = test::cube(8, s);
  for (const Vec3d shift : {Vec3d{2.5 * s, 0, 0}, Vec3d{0, 0, -0.6 * s}, Vec3d{0.1 * s, 0, 0},
                            Vec3d{1.2 * s, 0.9 * s, 1.6 * s}, Vec3d{12 * s, 0, 0}}) {
    const BodyCloud b = test::cube(8, s, shift);
    const ShapeError e = shape_error(a, b);
    const double expected = std::sqrt(shift.x * shift.x + shift.y * shift.y + shift.z * shift.z);
    EXPECT_NEAR(e.hausdorff, expected, 1e-12)
        << "shift " << shift.x << " " << shift.y << " " << shift.z;
    EXPECT_GT(e.mean_distance, 0.0);
    EXPECT_LE(e.mean_distance, e.hausdorff);
  }
}

// Two resolutions of one cube (8^3 at s and 16^3 at s/2, filling the same 8 s box): the distance
// is where their outermost particles sit, a quarter of the coarse spacing apart, not the spacing.
TEST(ShapeError, TwoResolutionsOfOneBodyAreAQuarterSpacingApart) {
  const double s = 1e-3;
  const BodyCloud coarse = test::cube(8, s, {s / 2, s / 2, s / 2});
  const BodyCloud fine = test::cube(16, s / 2, {s / 4, s / 4, s / 4});
  const ShapeError e = shape_error(coarse, fine);
  const double corner = std::sqrt(3.0) * s / 4;  // the fine corner particle beyond the coarse one
  EXPECT_NEAR(e.hausdorff, corner, 1e-9);
  // phi's boundary layers are one support radius (h = 2 s or s) wide: they differ near the faces.
  EXPECT_LT(e.fraction_l2, 0.15);
  EXPECT_LT(e.mean_distance, s / 50);
}

}  // namespace
}  // namespace gs::analysis

#include "analysis/temperature_error.h"

#include <gtest/gtest.h>

#include "lattice.h"

namespace gs::analysis {
namespace {

TEST(TemperatureError, IdenticalRunsDifferByZero) {
  const BodyCloud a = test::cube(6, 1e-3, {}, 900, {2e4, 0, -1e4});
  const TemperatureError e = temperature_error(a, a);
  ASSERT_TRUE(e.available);
  EXPECT_EQ(e.l2, 0.0);
  EXPECT_EQ(e.linf, 0.0);
  EXPECT_EQ(e.compared, 2 * 216);
  EXPECT_EQ(e.outside, 0);
}

// A uniform offset of 7 degC, at another resolution: the interpolation keeps constants exactly.
TEST(TemperatureError, AKnownOffsetIsThatOffset) {
  const double s = 1e-3;
  const BodyCloud a = test::cube(6, s, {}, 1000, {3e4, 1e4, 0});
  const BodyCloud b = test::cube(6, s, {}, 1007, {3e4, 1e4, 0});
  const TemperatureError e = temperature_error(a, b);
  EXPECT_NEAR(e.l2, 7.0, 1e-9);
  EXPECT_NEAR(e.linf, 7.0, 1e-9);
  EXPECT_NEAR(e.mean, 7.0, 1e-9);
  const BodyCloud fine_uniform = test::cube(12, s / 2, {}, 1007);
  const TemperatureError f = temperature_error(test::cube(6, s, {}, 1000), fine_uniform);
  EXPECT_NEAR(f.l2, 7.0, 1e-9);
  EXPECT_EQ(f.outside, 0);
}

TEST(TemperatureError, PointsOutsideTheOtherBodyAreLeftOutAndCounted) {
  const double s = 1e-3;
  const TemperatureError e =
      temperature_error(test::cube(4, s), test::cube(4, s, {10 * s, 0, 0}, 1000));
  EXPECT_EQ(e.compared, 0);
  EXPECT_EQ(e.outside, 128);
}

TEST(TemperatureError, ARunWithoutTemperaturesIsNotCompared) {
  BodyCloud b = test::cube(4, 1e-3);
  b.temperature.clear();
  EXPECT_FALSE(temperature_error(test::cube(4, 1e-3), b).available);
}

}  // namespace
}  // namespace gs::analysis

// The goldens' per-pixel metric (analysis/image_error.h) on constructed frames: a known number of
// pixels off by a known amount gives that failing fraction, mean and largest error.
#include "analysis/image_error.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace gs::analysis {
namespace {

TEST(ImageError, KnownChangedPixelsGiveTheirFractionMeanAndMax) {
  const int pixels = 1000;
  const std::vector<std::uint8_t> a(4 * pixels, 100);
  std::vector<std::uint8_t> b = a;
  // 3 pixels 9/255 too red (above the 8/255 threshold), 5 pixels 8/255 too blue (at it: pass).
  for (int p = 0; p < 3; ++p) b[4 * p] = 109;
  for (int p = 10; p < 15; ++p) b[4 * p + 2] = 92;
  const ImageDiff d = compare_images(a, b);
  EXPECT_DOUBLE_EQ(d.failing_fraction, 3.0 / pixels);
  EXPECT_DOUBLE_EQ(d.mean_error, (3 * 9 + 5 * 8) / (4.0 * pixels));
  EXPECT_EQ(d.max_error, 9);
  EXPECT_TRUE(d.matches());  // 0.3 % failing, mean 0.017/255: within the goldens' tolerance
}

TEST(ImageError, MoreThanHalfAPercentFailingOrAHighMeanDoesNotMatch) {
  const int pixels = 1000;
  const std::vector<std::uint8_t> a(4 * pixels, 50);
  std::vector<std::uint8_t> b = a;
  for (int p = 0; p < 6; ++p) b[4 * p + 3] = 200;  // 0.6 % of pixels fail
  EXPECT_FALSE(compare_images(a, b).matches());
  // Every channel of every pixel 3/255 off: none fails, but the mean 3/255 is over 0.5/255.
  std::vector<std::uint8_t> c(4 * pixels, 53);
  const ImageDiff d = compare_images(a, c);
  EXPECT_EQ(d.failing_fraction, 0.0);
  EXPECT_DOUBLE_EQ(d.mean_error, 3.0);
  EXPECT_FALSE(d.matches());
  EXPECT_EQ(compare_images(a, a).max_error, 0);
}

}  // namespace
}  // namespace gs::analysis

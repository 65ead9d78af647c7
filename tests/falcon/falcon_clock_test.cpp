// The pace of `replay` and `live` (io/falcon/falcon_clock.h): real time or a whole slow motion
// from the measured capacity, and steps held back until the wall clock reaches their end.
#include "io/falcon/falcon_clock.h"

#include <gtest/gtest.h>

#include <chrono>

namespace gs::falcon {
namespace {

TEST(ChooseTimeScale, RealTimeWithHeadroomElseTheSmallestWholeSlowMotion) {
  EXPECT_EQ(choose_time_scale(2.3), 1);
  EXPECT_EQ(choose_time_scale(1.34), 1);
  // 0.75 x 1.2 = 0.9 of real time: 1:2; 0.75 x 0.164 = 0.123: 1:9 (the 2-core CPU's live scene).
  EXPECT_EQ(choose_time_scale(1.2), 0.5);
  EXPECT_EQ(choose_time_scale(0.164), 1.0 / 9);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(GlassClock, AStepWaitsUntilTheWallClockReachesItsEnd) {
  for (const double scale : {1.0, 0.25}) {
    SCOPED_TRACE(scale);
    GlassClock clock(scale);
    const auto start = std::chrono::steady_clock::now();
    clock.start(2.0);  // a run that starts at glass time 2 s
    // Steps of 3 ms: each returns its end's device time and not before the wall clock has
    // reached it, less the millisecond a fast backend may run ahead.
    for (int k = 1; k <= 10; ++k) {
      const double device = clock.pace(2.0 + 0.003 * k);
      EXPECT_NEAR(device, 0.003 * k / scale, 1e-12);
      EXPECT_GE(seconds_since(start), device - 1e-3) << "step " << k;
    }
  }
}

}  // namespace
}  // namespace gs::falcon

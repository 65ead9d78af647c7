// When outputs are due and where adaptive steps land (app/output_schedule.h).
#include "app/output_schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gs::app {
namespace {

// k x interval as the landed steps set the time: the next landing after it is (k + 1) x interval,
// for intervals whose products round (0.1, 0.7, 1/3), so no output time is skipped or repeated.
TEST(OutputSchedule, NextMultipleStepsThroughEveryMultipleOnce) {
  for (double interval : {0.1, 0.7, 1.0 / 3.0, 1e-3, 2.5e-5}) {
    double t = 0;
    for (int k = 1; k <= 2000; ++k) {
      const double next = next_multiple(t, interval);
      ASSERT_EQ(next, k * interval) << interval << " k " << k;
      ASSERT_EQ(next_multiple(std::nextafter(next, 0.0), interval), next);
      t = next;
    }
  }
}

TEST(OutputSchedule, TimedCadencesLandWithDtAutoAndCountStepsWithAFixedDt) {
  OutputSpec outs;
  outs.dump_every = 7;
  outs.dump_interval = 0.01;
  outs.frame_interval = 0.004;
  SolverSpec solver;
  solver.dt_auto = true;
  solver.end_time = 0.03;
  solver.steps = kMaxRunSteps;  // as solver.end_time sets it
  const OutputSchedule adaptive(outs, solver, true);
  EXPECT_EQ(adaptive.next_landing(0), 0.004);
  EXPECT_EQ(adaptive.next_landing(0.009), 0.01);
  EXPECT_EQ(adaptive.next_landing(0.0299), 0.03);  // the end time, before the frame at 0.032
  EXPECT_TRUE(adaptive.dump_due(3, 0.01));
  EXPECT_FALSE(adaptive.dump_due(7, 0.0100001));  // the interval replaces dump_every
  EXPECT_TRUE(adaptive.frame_due(5, 2 * 0.004));
  EXPECT_FALSE(adaptive.done(1000000, 0.0299));
  EXPECT_TRUE(adaptive.done(1000001, 0.03));

  solver.dt_auto = false;
  solver.dt = 1e-3;
  solver.steps = 30;
  const OutputSchedule fixed(outs, solver, false);
  EXPECT_EQ(fixed.next_landing(0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(fixed.dump_due(20, 0.019999));  // every 10 steps of 1 ms
  EXPECT_FALSE(fixed.dump_due(7, 0.007));
  EXPECT_FALSE(fixed.frame_due(4, 0.004));  // frames off
  EXPECT_TRUE(fixed.done(30, 0.0299));
}

}  // namespace
}  // namespace gs::app

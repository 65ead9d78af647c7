#include "io/falcon/falcon_session.h"
#include "tests/core/test_cloud.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <sstream>
#include <vector>

#include "backends/backends.h"
#include "core/thesis_scenes.h"
#include "io/falcon/falcon_driver.h"
#include "io/scenario_yaml.h"

namespace gs::falcon {
namespace {

const std::string kSessionPath =
    std::string(GS_SOURCE_DIR) + "/scenarios/falcon/pull-spike-session.csv";
const std::string kScenePath =
    std::string(GS_SOURCE_DIR) + "/scenarios/falcon/pull-spike-falcon.yaml";

bool slow_tests_enabled() {
  const char* v = std::getenv("GLASSSIM_SLOW_TESTS");
  return v && std::string(v) == "1";
}

TEST(FalconSampleSession, FileIsWhatTheGeneratorWrites) {
  std::ifstream in(kSessionPath);
  ASSERT_TRUE(in) << kSessionPath;
  std::ostringstream text;
  text << in.rdbuf();
  // Regenerate with tools/make-falcon-session after changing pull_spike_hand().
  EXPECT_EQ(text.str(),
            format_log(scripted_session(pull_spike_hand(), kPullSpikeSessionSeconds, 250, 1)));
}

// The scene side of scenarios/pull-spike.yaml: a 16 mm cube centred at z = 0.02 m, top face at
// z = 0.0275 m, its tweezers gripping at z = 0.0265 m from 0.4 s and pulling 8 mm up by 1 s;
// scenarios/falcon/pull-spike-falcon.yaml keeps the default mapping.
TEST(FalconSampleSession, HeatsTheTopThenGripsAndPullsUp) {
  const FalconDriver d(read_falcon_log(kSessionPath), FalconSpec{});
  constexpr double kTop = 0.0275, kGripZ = 0.0265;
  double heat_start = -1, heat_end = -1, grip_start = -1, grip_end = -1;
  double grip_z = 0, release_z = 0;
  for (double t = 0; t <= d.duration(); t += 1e-3) {
    const ToolCommands c = d.at(t);
    const BurnerCommand& b = c.burners[0];
    const TweezersCommand& w = c.tweezers[0];
    if (b.heat) {
      if (heat_start < 0) heat_start = t;
      heat_end = t;
      // The flame stays on the axis over the top face, within its heating radius of the face; it
      // dips no deeper than the grip point just before the switch.
      EXPECT_LT(std::hypot(b.position.x, b.position.y), 1e-6);
      EXPECT_GE(b.position.z, kGripZ - 1e-9);
      EXPECT_LT(b.position.z - kTop, b.radius);
    }
    if (w.grip) {
      if (grip_start < 0) {
        grip_start = t;
        grip_z = w.position.z;
      }
      grip_end = t;
      release_z = w.position.z;
    }
  }
  EXPECT_EQ(heat_start, 0.0);
  EXPECT_NEAR(heat_end, 0.4, 0.005);  // then the bench torch takes over
  EXPECT_GT(grip_start, heat_end);
  EXPECT_LT(grip_start - heat_end, 0.01);  // the softened skin cools outside a flame
  EXPECT_NEAR(grip_z, kGripZ, 1e-6);       // where the scripted tweezers grip
  EXPECT_GT(release_z - grip_z, 0.0075);   // pulls up like scenarios/pull-spike.yaml (8 mm)
  EXPECT_NEAR(grip_end, d.duration(), 1e-3);
}

// `glasssim replay scenarios/falcon/pull-spike-session.csv --scenario
// scenarios/falcon/pull-spike-falcon.yaml` through the library: that scenario (the pull-spike body
// and its bench torch) driven by the session for its solver.steps, as app/cmd_replay.cpp drives it;
// the neck splits and leaves a spike on the body, as the scripted scene's does (0.5 spacings,
// tests/core GlassScenes.PullSpike).
TEST(FalconSampleSession, ReplaySplitsTheGlassAndLeavesASpike) {
  if (!slow_tests_enabled())
    GTEST_SKIP() << "scene test: set GLASSSIM_SLOW_TESTS=1 (4000 implicit steps, 15-30 min on a "
                    "busy 2-core machine)";
  const Scenario scene = load_scenario(kScenePath);
  const FalconDriver d(read_falcon_log(kSessionPath), scene.falcon);
  auto sim = make_simulation(scene);
  const double dt = scene.solver.dt;
  const double h = scene.physics.smoothing_length_ratio * scene.body.spacing;
  std::vector<int> piece;
  while (sim->step_index() < scene.solver.steps) {
    const double t = sim->time() + dt;
    sim->step(with_bench_torches(d.at(t), scene.heat_passes, t));
    if (sim->step_index() % 5000 == 0)
      std::printf("t %.2f s: gripped %d pieces %d\n", sim->time(), sim->stats().gripped,
                  test::connected_pieces(sim->snapshot().find("position")->f32, h, &piece));
  }
  const Snapshot end = sim->snapshot();
  const test::SplitShape shape = test::measure_split(end.find("position")->f32, h);
  EXPECT_GE(shape.pieces, 2);
  std::printf("%d pieces; main piece %d of %d particles; spike %.2f mm above the shoulder\n",
              shape.pieces, shape.main_piece_size, end.count, shape.spike * 1e3);
  EXPECT_GT(shape.spike, 0.5 * scene.body.spacing);
}

}  // namespace
}  // namespace gs::falcon

#include "io/falcon/falcon_session.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/falcon/falcon_driver.h"

namespace gs::falcon {
namespace {

const std::string kSessionPath =
    std::string(GS_SOURCE_DIR) + "/scenarios/falcon/pull-spike-session.csv";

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
// z = 0.0275 m; scenarios/falcon/pull-spike-falcon.yaml keeps the default mapping.
TEST(FalconSampleSession, HeatsTheTopThenGripsAndPullsUp) {
  const FalconDriver d(read_falcon_log(kSessionPath), FalconSpec{});
  constexpr double kTop = 0.0275;
  double heat_start = -1, heat_end = -1, grip_start = -1, grip_end = -1;
  double grip_z = 0, release_z = 0;
  for (double t = 0; t <= d.duration(); t += 1e-3) {
    const ToolCommands c = d.at(t);
    const BurnerCommand& b = c.burners[0];
    const TweezersCommand& w = c.tweezers[0];
    if (b.heat) {
      if (heat_start < 0) heat_start = t;
      heat_end = t;
      // The flame stays over the top face, within its heating radius of it.
      EXPECT_LT(std::hypot(b.position.x, b.position.y), 0.003);
      EXPECT_GT(b.position.z, kTop);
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
  EXPECT_GE(heat_start, 0.0);
  EXPECT_GT(grip_start, heat_end);
  EXPECT_GT(heat_end - heat_start, 0.8);
  EXPECT_LT(grip_z, kTop);               // closes inside the top layer
  EXPECT_GT(grip_z, kTop - 0.0015);      // within one grip radius of the surface
  EXPECT_GT(release_z - grip_z, 0.010);  // pulls a spike more than 10 mm long
  EXPECT_GT(grip_end, grip_start + 0.9);
}

}  // namespace
}  // namespace gs::falcon

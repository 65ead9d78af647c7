#include "io/falcon/falcon_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "backends/backends.h"
#include "core/tool_path.h"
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

const std::string kScriptedScenePath = std::string(GS_SOURCE_DIR) + "/scenarios/pull-spike.yaml";

// The active flames of one step's commands.
std::vector<BurnerCommand> flames(const ToolCommands& c) {
  std::vector<BurnerCommand> on;
  for (const BurnerCommand& b : c.burners)
    if (b.heat) on.push_back(b);
  return on;
}

// `glasssim replay scenarios/falcon/pull-spike-session.csv --scenario
// scenarios/falcon/pull-spike-falcon.yaml` commands the tools of scenarios/pull-spike.yaml, as
// app/cmd_replay.cpp drives them (the session through the Falcon mapping, with the scene's bench
// torch), at each of its 5000 steps: the same flames (position within 1 um) and the tweezers
// gripping at the same steps and places (within 1 um), but for the hand's flame dipping to the grip
// point in the last 20 ms before the grip at 0.4 s and one session sample (4 ms) after it. So the
// replay pulls the spike GlassScenes.PullSpike pulls (tests/core, simulated to the separation), up
// to that dip; ReplayStepsAsTheScriptedScene checks the steps themselves.
TEST(FalconSampleSession, CommandsAreThoseOfTheScriptedPullSpikeButForTheDip) {
  const Scenario falcon_scene = load_scenario(kScenePath);
  const Scenario scripted = load_scenario(kScriptedScenePath);
  const FalconDriver d(read_falcon_log(kSessionPath), falcon_scene.falcon);
  ASSERT_EQ(falcon_scene.solver.end_time, scripted.solver.steps * scripted.solver.dt);
  const double dt = scripted.solver.dt;  // the commands at each of the scripted scene's steps
  int compared = 0, gripped = 0;
  for (long long k = 1; k <= scripted.solver.steps; ++k) {
    const double t = k * dt;
    if (t > 0.38 - 1e-9 && t < 0.404 + 1e-9) continue;  // the dip, the switch to pull
    if (std::abs(t - 0.6) < 0.5 * dt) continue;  // the flames go out within rounding of 0.6 s
    const ToolCommands replay = with_bench_torches(d.at(t), falcon_scene.heat_passes, t);
    const ToolCommands script = evaluate_tool_paths(scripted.tools, scripted.heat_passes, t);
    const std::vector<BurnerCommand> a = flames(replay), b = flames(script);
    ASSERT_EQ(a.size(), b.size()) << "t " << t;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_LT(length(a[i].position - b[i].position), 1e-6) << "t " << t;
      EXPECT_EQ(a[i].radius, b[i].radius) << "t " << t;
      EXPECT_EQ(a[i].temperature, b[i].temperature) << "t " << t;
    }
    ASSERT_EQ(replay.tweezers.size(), 1u);
    ASSERT_EQ(script.tweezers.size(), 1u);
    const TweezersCommand& w = replay.tweezers[0];
    const TweezersCommand& v = script.tweezers[0];
    ASSERT_EQ(w.grip, v.grip) << "t " << t;
    if (w.grip) {
      EXPECT_LT(length(w.position - v.position), 1e-6) << "t " << t;
      EXPECT_EQ(w.radius, v.radius);
      ++gripped;
    }
    ++compared;
  }
  EXPECT_GT(compared, 4800);  // all but the ~120 steps of the dip and the switch
  EXPECT_GT(gripped, 2900);   // the pull, 0.404 to 1 s
}

// The replay's first 0.05 s (the heating) step as the scripted scene's with the Falcon scene's
// time steps (dt auto): the Falcon scenario (its base chain), the driver's commands and the bench
// torch reach the simulation as the scripted tools do, particle for particle. Together with the
// commands above, the replay is the scripted pull-spike but for the dip; a replay of the whole
// second is left to `glasssim replay` (README, "Novint Falcon"; docs/physics.md, "Pull spike": it
// separates as the scene does).
TEST(FalconSampleSession, ReplayStepsAsTheScriptedScene) {
  if (!slow_tests_enabled())
    GTEST_SKIP() << "scene test: set GLASSSIM_SLOW_TESTS=1 (2 x 0.05 s of implicit steps)";
  const Scenario falcon_scene = load_scenario(kScenePath);
  Scenario scripted = load_scenario(kScriptedScenePath);
  scripted.solver = falcon_scene.solver;
  const FalconDriver d(read_falcon_log(kSessionPath), falcon_scene.falcon);
  auto replay = make_simulation(falcon_scene);
  auto script = make_simulation(scripted);
  replay->set_landing(0.05);
  script->set_landing(0.05);
  while (replay->time() < 0.05) {
    const double t = replay->time() + replay->next_dt();
    replay->step(with_bench_torches(d.at(t), falcon_scene.heat_passes, t));
    const double u = script->time() + script->next_dt();
    script->step(evaluate_tool_paths(scripted.tools, scripted.heat_passes, u));
  }
  const Snapshot a = replay->snapshot(), b = script->snapshot();
  ASSERT_EQ(a.count, b.count);
  double dx = 0, dtemp = 0, heated = 0;
  const auto& xa = a.find("position")->f32;
  const auto& xb = b.find("position")->f32;
  const auto& ta = a.find("temperature")->f32;
  const auto& tb = b.find("temperature")->f32;
  for (std::size_t i = 0; i < xa.size(); ++i) dx = std::max(dx, double(std::abs(xa[i] - xb[i])));
  for (std::size_t i = 0; i < ta.size(); ++i) {
    dtemp = std::max(dtemp, double(std::abs(ta[i] - tb[i])));
    heated = std::max(heated, double(tb[i]) - scripted.body.temperature);
  }
  std::printf(
      "after %.3f s: positions within %.3g m, temperatures within %.3g K; the flame has "
      "heated the top by %.1f K\n",
      replay->time(), dx, dtemp, heated);
  EXPECT_EQ(replay->time(), script->time());
  EXPECT_GT(heated, 10.0);  // the flame has done something to compare
  EXPECT_LT(dx, 1e-7);      // 1e-4 spacings
  EXPECT_LT(dtemp, 1e-3);
}

}  // namespace
}  // namespace gs::falcon

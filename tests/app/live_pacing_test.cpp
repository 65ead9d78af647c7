// `live --device simulated` and `replay` keep real time where the backend can and otherwise a
// stated slow motion (io/falcon/falcon_clock.h), and say which in stderr and the report.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "io/dump_hdf5.h"
#include "io/falcon/falcon_log.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace {

const std::string kScene = std::string(GS_SOURCE_DIR) + "/scenarios/falcon/pull-spike-falcon.yaml";
const std::string kSession =
    std::string(GS_SOURCE_DIR) + "/scenarios/falcon/pull-spike-session.csv";

double report_number(const std::filesystem::path& dir, const std::string& key) {
  std::ifstream in(dir / "report.json");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  if (!std::regex_search(s, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return -1;
  return std::stod(m[1]);
}

// A scene small enough for any backend to run faster than real time: 27 particles 4 mm apart, no
// viscosity, dt 0.5 ms, 0.2 s of glass.
std::string tiny(const std::filesystem::path& out) {
  return " --scenario " + kScene + " --out " + out.string() +
         " --set body.particles_per_side=3 --set body.spacing=4e-3 --set "
         "physics.viscosity.enabled=false"
         " --set solver.dt=5e-4 --set solver.steps=400 --set outputs.frame_interval=0"
         " --set outputs.dump_interval=0 --quiet";
}

TEST(LivePacing, ASmallSceneRunsInRealTime) {
  const auto out = scratch_dir("live-real-time");
  const Result r = run_glasssim("live --device simulated" + tiny(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("live: real time"), std::string::npos) << r.output;
  EXPECT_EQ(report_number(out, "time_scale"), 1.0);
  // 0.2 s of glass in about 0.2 s of wall time: waits keep it from running ahead.
  const double ratio = report_number(out, "realtime_ratio");
  EXPECT_GT(ratio, 0.8) << r.output;
  EXPECT_LT(ratio, 1.02) << r.output;
  EXPECT_GE(report_number(out, "wall_time_s"), 0.2);
  // The glass trails the hand by about a step (0.5 ms) and its computation; what a busy machine
  // adds stays within the ratio's bound above.
  const double lag = report_number(out, "pace_lag_max_s");
  EXPECT_GT(lag, 0) << r.output;
  EXPECT_LT(lag, 0.1) << r.output;

  const auto replay_out = scratch_dir("replay-real-time");
  const Result replay = run_glasssim("replay " + kSession + tiny(replay_out));
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("replay: real time"), std::string::npos) << replay.output;
  EXPECT_LT(report_number(replay_out, "realtime_ratio"), 1.02);
}

TEST(LivePacing, TheFullSceneOnTheCpuRunsInAStatedSlowMotion) {
  // 4096 particles of implicit viscosity at ~3 ms steps: no CPU makes 340 such steps per second
  // (the 2-core machine ~50, an H200 ~800).
  const auto out = scratch_dir("live-slow-motion");
  const Result r =
      run_glasssim("live --device simulated --scenario " + kScene + " --out " + out.string() +
                   " --set solver.backend=cpu --set solver.steps=150"
                   " --set outputs.frame_every=0 --set outputs.dump_every=0 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("live: slow motion 1:([0-9]+)")))
      << r.output;
  const double n = std::stod(m[1]);
  EXPECT_GT(n, 1);
  EXPECT_NE(r.output.find("device time is scaled by the same factor"), std::string::npos);
  const double scale = report_number(out, "time_scale");
  EXPECT_NEAR(scale, 1 / n, 1e-9);
  // Paced: never ahead of the stated rate; behind it only by what the machine's load takes.
  const double ratio = report_number(out, "realtime_ratio");
  EXPECT_LT(ratio, 1.05 * scale) << r.output;
  EXPECT_GT(ratio, 0.3 * scale) << r.output;
}

TEST(LivePacing, AReplayOfALiveRecordingGivesTheSameGlass) {
  // The simulated hand grips 27 particles 4 mm apart at 0.4 s and pulls them (as in
  // LiveForceFeedback below). Live, each step takes the hand at its end interpolated between the
  // device's samples, session time starting at the first step; replay interpolates the log the
  // same way: the glass is the same bit for bit.
  const std::string scene =
      " --scenario " + kScene +
      " --set body.particles_per_side=3 --set body.spacing=4e-3 --set body.center=[0,0,0.0235]"
      " --set body.holder.kind=bottom_layer --set solver.dt=2.5e-4 --set solver.steps=2000"
      " --set physics.viscosity.solver=explicit --set physics.viscosity.max=25"
      " --set physics.viscosity.freeze_above=1e6 --set falcon.tweezers_radius=3.5e-3"
      " --set outputs.frame_every=0 --set outputs.dump_every=1000 --quiet";
  const auto live_out = scratch_dir("live-recorded");
  const std::string log = (live_out / "session.csv").string();
  const Result live = run_glasssim("live --device simulated --record " + log + " --out " +
                                   live_out.string() + scene);
  ASSERT_EQ(live.exit_code, 0) << live.output;
  ASSERT_NE(live.output.find("live: real time"), std::string::npos) << live.output;
  const auto replay_out = scratch_dir("live-replayed");
  const Result replay = run_glasssim("replay " + log + " --out " + replay_out.string() + scene);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;

  const std::string dump = "/pull-spike-falcon.h5";
  const Snapshot a = read_dump_frame(live_out.string() + dump, -1);
  const Snapshot b = read_dump_frame(replay_out.string() + dump, -1);
  ASSERT_EQ(a.step, 2000);
  ASSERT_EQ(b.step, 2000);
  for (const char* field : {"position", "velocity", "temperature", "flags"}) {
    ASSERT_NE(a.find(field), nullptr) << field;
    EXPECT_EQ(a.find(field)->f32, b.find(field)->f32) << field;
    EXPECT_EQ(a.find(field)->f64, b.find(field)->f64) << field;
    EXPECT_EQ(a.find(field)->u32, b.find(field)->u32) << field;
  }
  const Snapshot start = read_dump_frame(live_out.string() + dump, 0);
  ASSERT_EQ(start.step, 0);
  EXPECT_FALSE(a.find("position")->f32 == start.find("position")->f32 &&
               a.find("position")->f64 == start.find("position")->f64)
      << "the glass did not move";
  // The log starts with the glass's first step.
  EXPECT_LT(falcon::read_falcon_log(log).samples.front().time, 0.002);
}

TEST(LiveForceFeedback, TheGlassPullingOnTheTweezersReachesTheDevice) {
  // The wiring from the simulation to the device (ToolDriver::after_step): 27 particles 4 mm apart
  // held by their lowest layer, the top middle ones near where the simulated hand grips (scene z
  // 0.0265 m, radius 3.5 mm) at 0.4 s. The force's direction and size against the physics are
  // GripReaction.* and FalconLive.TheSimulatedGlassPullReachesTheMotors; this coarse body's
  // pressure pushes its gripped particles about too much for a direction here.
  const auto out = scratch_dir("live-force");
  const std::string log = (out / "session.csv").string();
  const Result r = run_glasssim(
      "live --device simulated --force-feedback --record " + log + " --scenario " + kScene +
      " --out " + out.string() +
      " --set body.particles_per_side=3 --set body.spacing=4e-3 --set body.center=[0,0,0.0235]"
      " --set body.holder.kind=bottom_layer --set solver.dt=2.5e-4 --set solver.steps=2400"
      // The explicit 25 Pa s of the thesis preset: the scene's implicit solve at 5e4 Pa s steps
      // this body 5x slower than the live pace, so the hand (on device time) would run ahead of
      // the glass and close the grip above it.
      " --set physics.viscosity.solver=explicit --set physics.viscosity.max=25"
      " --set physics.viscosity.freeze_above=1e6"
      " --set falcon.force_scale=100 --set falcon.tweezers_radius=3.5e-3"
      " --set outputs.frame_every=0 --set outputs.dump_every=0 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const falcon::FalconLog session = falcon::read_falcon_log(log);
  ASSERT_TRUE(session.has_force);
  int before = 0, gripping = 0, felt = 0;
  for (const falcon::FalconSample& s : session.samples) {
    if (s.time < 0.39) {
      ++before;
      EXPECT_EQ(length(s.force), 0.0) << s.time;  // nothing gripped yet
    } else if (s.time > 0.45 && (s.buttons & 1)) {
      ++gripping;
      // The weight of two gripped particles alone, scaled by 100, is 0.28 N.
      if (length(s.force) > 0.01) ++felt;
    }
  }
  EXPECT_GT(before, 100);
  ASSERT_GT(gripping, 50);
  EXPECT_GT(felt, gripping * 9 / 10) << felt << " of " << gripping;
}

}  // namespace
}  // namespace gs::test

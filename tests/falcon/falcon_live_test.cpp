#include "io/falcon/falcon_live.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "backends/backends.h"
#include "io/falcon/falcon_force_feedback.h"
#include "io/falcon/falcon_libusb.h"
#include "io/falcon/falcon_simulated.h"
#include "tests/core/pulled_block.h"

namespace gs::falcon {
namespace {

std::string tmp(const std::string& name) {
  return std::string(GS_TEST_TMP_DIR) + "/" + name;
}

std::vector<std::uint8_t> fake_firmware() {
  std::vector<std::uint8_t> image(1000);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = static_cast<std::uint8_t>(i * 37 + 11);
  return image;
}

// A slow hand: 1 cm/s along x, mode pressed at 0.1 s, grip held from 0.2 s to 0.3 s.
SimulatedHand slow_hand() {
  SimulatedHand h;
  h.position = [](double t) { return Vec3d{-0.02 + 0.01 * t, 0.005, -0.01}; };
  h.buttons = [](double t) {
    std::uint8_t b = 0;
    if (t >= 0.10 && t < 0.12) b |= 0x2;
    if (t >= 0.20 && t < 0.30) b |= 0x1;
    return b;
  };
  return h;
}

struct Rig {
  std::shared_ptr<SimulatedFalcon> device;
  std::unique_ptr<LiveSession> session;
};

Rig rig(SimulatedFalconOptions device_options, LiveOptions options) {
  auto device = std::make_shared<SimulatedFalcon>(std::move(device_options));
  return {device,
          std::make_unique<LiveSession>(simulated_falcon_opener(device), std::move(options))};
}

void wait_for(const LiveSession& s, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (s.status().elapsed < seconds &&
         std::chrono::steady_clock::now() < deadline + std::chrono::seconds(2))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

TEST(FalconLive, UploadsFirmwareHomesLoopsAndRecords) {
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  LiveOptions opt;
  opt.firmware = fake_firmware();
  opt.record_path = tmp("live_session.csv");
  Rig r = rig(dev, opt);
  r.session->start();
  EXPECT_EQ(r.device->firmware_bytes(), 1000);
  EXPECT_TRUE(r.device->running());
  wait_for(*r.session, 0.4);
  const LiveStatus s = r.session->status();
  r.session->stop();
  EXPECT_TRUE(s.running);
  EXPECT_FALSE(s.unplugged);
  EXPECT_EQ(s.error, "");
  // The loop keeps near its 1 kHz.
  EXPECT_GT(s.frames / s.elapsed, 700.0);
  EXPECT_LE(s.missed, s.loops / 100);

  const FalconLog log = read_falcon_log(opt.record_path);
  ASSERT_GT(log.samples.size(), 250u);
  const SimulatedHand hand = slow_hand();
  double worst = 0;
  bool saw_heat = false, saw_grip_in_heat = false;
  for (const FalconSample& x : log.samples) {
    // Encoder quantisation (~40 um of arm) and a few ms between device and host clocks.
    worst = std::fmax(worst, length(x.position - hand.position(x.time)));
    if (x.mode == FalconMode::kHeat) saw_heat = true;
    if (x.mode == FalconMode::kHeat && (x.buttons & 1)) saw_grip_in_heat = true;
    if (x.time < 0.09) {
      EXPECT_EQ(x.mode, FalconMode::kPull);
    }
  }
  EXPECT_LT(worst, 2e-4);
  EXPECT_TRUE(saw_heat);
  EXPECT_TRUE(saw_grip_in_heat);
  // Homing was honoured (the unhomed encoder offset never reached the log) and asked for in every
  // frame, as libnifalcon says the firmware needs to stay homed.
  EXPECT_TRUE(r.device->last_host_frame().homing);
  EXPECT_EQ(r.device->frames_without_homing(), 0);
  EXPECT_EQ(r.device->opens(), 1);
  EXPECT_EQ(r.device->last_host_frame().motor, (std::array<std::int16_t, 3>{0, 0, 0}));
}

TEST(FalconLive, RecordThenReplayGivesTheSameToolPath) {
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  dev.hand.buttons = [](double t) -> std::uint8_t { return t >= 0.1 && t < 0.2 ? 0x1 : 0; };
  dev.firmware_loaded = true;
  LiveOptions opt;
  opt.record_path = tmp("replay_session.csv");
  opt.spec.scale = 0.3;
  opt.spec.rotation_deg = {10, 20, 30};
  Rig r = rig(dev, opt);
  r.session->start();
  // What the simulation saw live, polled at its own pace.
  // On a loaded machine this loop may be descheduled for many milliseconds: it polls for 0.3 s of
  // device time and for at least 60 polls, whichever is longer.
  std::vector<std::pair<FalconSample, ToolCommands>> seen;
  while (r.session->status().elapsed < 0.3 || seen.size() < 60) {
    FalconSample sample;
    const ToolCommands live = r.session->latest(&sample);
    seen.emplace_back(sample, live);
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  r.session->stop();
  const FalconLog log = read_falcon_log(opt.record_path);
  const FalconDriver replay(log, opt.spec);
  int compared = 0;
  for (const auto& [sample, live] : seen) {
    if (sample.time <= 0) continue;
    const ToolCommands back = replay.at(sample.time);
    EXPECT_NEAR(length(back.tweezers[0].position - live.tweezers[0].position), 0, 1e-9);
    EXPECT_EQ(back.tweezers[0].grip, live.tweezers[0].grip) << sample.time;
    EXPECT_EQ(back.burners[0].heat, live.burners[0].heat);
    ++compared;
  }
  EXPECT_GT(compared, 50);
  // The grip closes in the replay between the last recorded sample before the scripted press
  // (t = 0.1 s) and the first one after it: the device loop's period, or longer where the machine
  // delayed that loop.
  double closed_at = -1;
  for (double t = 0; t < 0.3 && closed_at < 0; t += 1e-5)
    if (replay.at(t).tweezers[0].grip) closed_at = t;
  double before = 0, after = 1e9;
  for (const FalconSample& s : log.samples) {
    if (s.time < 0.1) before = s.time;
    if (s.time >= 0.1 && after > 1e8) after = s.time;
  }
  EXPECT_GE(closed_at, before - 1e-5);
  EXPECT_LE(closed_at, after + 1e-5);
}

TEST(FalconLive, WaitForSampleReturnsOnceTheDeviceHasSampledThatTime) {
  // A paced live step asks for the hand at its end, which the I/O loop samples within a
  // millisecond of the wall clock reaching it (cmd_live.cpp): it waits for a sample at or after
  // that time, so that at() interpolates (commands_between) instead of holding the newest one.
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  dev.firmware_loaded = true;
  Rig r = rig(dev, LiveOptions{});
  r.session->start();
  for (int k = 0; k < 20; ++k) {
    const double t = r.session->latest_sample().time + 0.0031;
    ASSERT_TRUE(r.session->wait_for_sample(t, 1.0)) << "step " << k;
    EXPECT_GE(r.session->latest_sample().time, t) << "step " << k;
  }
  // No sample 100 s ahead comes within the timeout, and none at all once the loop has ended.
  const auto before = std::chrono::steady_clock::now();
  EXPECT_FALSE(r.session->wait_for_sample(100, 0.05));
  EXPECT_GE(std::chrono::steady_clock::now() - before, std::chrono::milliseconds(50));
  r.session->stop();
  const auto stopped = std::chrono::steady_clock::now();
  EXPECT_FALSE(r.session->wait_for_sample(100, 60));
  EXPECT_LT(std::chrono::steady_clock::now() - stopped, std::chrono::seconds(10));
}

TEST(FalconLive, UnplugEndsCleanlyAndKeepsTheLog) {
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  dev.unplug_after = 0.15;
  dev.firmware_loaded = true;
  LiveOptions opt;
  opt.record_path = tmp("unplug_session.csv");
  Rig r = rig(dev, opt);
  r.session->start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (r.session->status().running && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const LiveStatus s = r.session->status();
  EXPECT_FALSE(s.running);
  EXPECT_TRUE(s.unplugged);
  EXPECT_NO_THROW(r.session->stop());
  const FalconLog log = read_falcon_log(opt.record_path);
  EXPECT_GT(log.samples.size(), 100u);
  EXPECT_NEAR(log.samples.back().time, 0.15, 0.01);
}

TEST(FalconLive, ForceFeedbackSendsJacobianTransposeTorques) {
  SimulatedFalconOptions dev;
  dev.hand.position = [](double) { return Vec3d{0.01, -0.01, 0.005}; };
  dev.hand.buttons = [](double) -> std::uint8_t { return 1; };
  dev.firmware_loaded = true;
  LiveOptions opt;
  opt.force_feedback = true;
  opt.spec.force_scale = 100;  // glass forces are small; the scale brings them to the hand
  opt.record_path = tmp("force_session.csv");
  Rig r = rig(dev, opt);
  r.session->start();
  r.session->set_grip_reaction({-0.001, -0.002, -0.01});
  wait_for(*r.session, 0.1);
  const HostFrame sent = r.device->last_host_frame();
  const FalconSample at = r.session->latest_sample();
  r.session->stop();
  // The glass pulls the tweezers down the scene's z: the hand is pulled down the device's y.
  const Vec3d force = feedback_force(SceneMapping(opt.spec), {-0.001, -0.002, -0.01});
  EXPECT_NEAR(force.y, -1.0, 1e-12);
  Vec3d torque;
  ASSERT_TRUE(arm_torques(Geometry{}, device_to_kinematic(at.position), force, &torque));
  const auto expected = motor_commands(torque);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NE(expected[i], 0);
    EXPECT_NEAR(sent.motor[i], expected[i], 3) << i;
  }
  // The log records the force sent.
  const FalconLog log = read_falcon_log(opt.record_path);
  ASSERT_TRUE(log.has_force);
  EXPECT_NEAR(log.samples.back().force.y, -1.0, 1e-6);
}

TEST(FalconLive, TheSimulatedGlassPullReachesTheMotors) {
  // The grip reaction of a simulation (core/grip_reaction.h), handed to the session after every
  // step as `live` does, drives the simulated Falcon's motors: a 10^3 block held by its two
  // lowest layers, gripped 1 mm under its top and pulled up at 15 mm/s through 25 Pa s.
  const SimulationSetup s = test::pulled_block_setup();
  auto sim = make_simulation(s);

  SimulatedFalconOptions dev;
  const Vec3d hand = {0.01, -0.01, 0.005};
  dev.hand.position = [hand](double) { return hand; };
  dev.hand.buttons = [](double) -> std::uint8_t { return 1; };
  dev.firmware_loaded = true;
  LiveOptions opt;
  opt.force_feedback = true;
  opt.spec.force_scale = 100;
  Rig r = rig(dev, opt);
  r.session->start();
  for (int k = 1; k <= 1000; ++k) {
    sim->step(test::pulled_block_commands(s, {0, 0, 1}, 0.015, k));
    r.session->set_grip_reaction(sim->grip_reactions().at(0));
  }
  const Vec3d reaction = sim->grip_reactions().at(0);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // a few I/O loops with it
  const HostFrame sent = r.device->last_host_frame();
  const FalconSample at = r.session->latest_sample();
  r.session->stop();
  // The glass holds the tweezers back: the grip is pulled down (device -y).
  const Vec3d force = feedback_force(SceneMapping(opt.spec), reaction);
  EXPECT_LT(reaction.z, -1e-3);
  EXPECT_LT(force.y, -0.1);
  Vec3d torque;
  ASSERT_TRUE(arm_torques(Geometry{}, device_to_kinematic(at.position), force, &torque));
  const auto expected = motor_commands(torque);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NE(expected[i], 0);
    EXPECT_NEAR(sent.motor[i], expected[i], 3) << i;
  }
}

TEST(FalconLive, CorruptFirmwareEchoIsRetriedAfterAReopenThenARunErrorNamingTheByte) {
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  dev.corrupt_echo_at = 130;
  LiveOptions opt;
  opt.firmware = fake_firmware();
  Rig r = rig(dev, opt);
  try {
    r.session->start();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "Falcon firmware upload on simulated Falcon: echo mismatch at byte 130 of 1000 (10 "
              "attempts, the device reopened between them)");
  }
  EXPECT_EQ(r.device->opens(), kFirmwareAttempts);

  // Two bad uploads, then a good one: the session runs on the third, after two reopens.
  dev.corrupt_uploads = 2;
  Rig again = rig(dev, opt);
  again.session->start();
  EXPECT_TRUE(again.device->running());
  EXPECT_EQ(again.device->firmware_bytes(), 1000);
  EXPECT_EQ(again.device->opens(), 3);
  again.session->stop();
}

TEST(FalconLive, AFrameWithoutTheHomingBitLosesTheHomingOfTheSimulatedFalcon) {
  // The simulated device models what libnifalcon documents, so that the session's frames can be
  // checked against it: one frame without the bit, and the encoders lose their origin.
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  dev.firmware_loaded = true;
  dev.homing_frames = 3;
  SimulatedFalcon falcon(dev);
  FtdiPort port(falcon);
  enter_normal_mode(port);
  auto exchange = [&](bool homing) {
    HostFrame out;
    out.homing = homing;
    const Frame bytes = encode_host(out);
    port.write(bytes.data(), kFrameSize);
    std::uint8_t buf[kUsbPacketSize];
    FrameReader reader;
    DeviceFrame in;
    for (int i = 0; i < 4; ++i)
      for (const Frame& f : reader.push(buf, port.read(buf, kUsbPacketSize, 5)))
        if (decode_device(f, &in)) return in;
    ADD_FAILURE() << "no answer";
    return in;
  };
  for (int i = 0; i < 3; ++i) exchange(true);
  EXPECT_EQ(exchange(true).homed, 7);
  const DeviceFrame lost = exchange(false);
  EXPECT_EQ(lost.homed, 0);
  EXPECT_EQ(falcon.frames_without_homing(), 1);
}

TEST(FalconLive, WithoutFirmwareTheUserIsToldToGiveIt) {
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  Rig r = rig(dev, LiveOptions{});
  try {
    r.session->start();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no firmware answers on simulated Falcon: pass the Novint firmware file with "
              "--firmware FILE (glasssim does not ship it)");
  }
}

TEST(FalconLive, HomingThatNeverFinishesTimesOut) {
  SimulatedFalconOptions dev;
  dev.hand = slow_hand();
  dev.homing_frames = 1 << 30;
  LiveOptions opt;
  opt.firmware = fake_firmware();
  opt.homing_timeout = 0.05;
  Rig r = rig(dev, opt);
  EXPECT_THROW(r.session->start(), RunError);
}

TEST(FalconLive, RealUsbWithoutAFalconSaysSo) {
  // No Falcon is plugged into a test machine; where one is, this test has nothing to show.
  int count = 0;
  try {
    count = count_usb_falcons();
  } catch (const RunError& e) {
    GTEST_SKIP() << "libusb cannot run here: " << e.what();
  }
  if (count > 0) GTEST_SKIP() << "a real Falcon is connected";
  try {
    open_usb_falcon(0);
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no Novint Falcon (USB 0403:cb48) number 0 found: 0 connected (try --device "
              "simulated for the simulated Falcon)");
  }
}

}  // namespace
}  // namespace gs::falcon

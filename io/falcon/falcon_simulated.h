// A simulated Falcon behind UsbLink: it emulates the FTDI bridge (baud divisor, DTR, latency
// timer, two status bytes per packet) and the device (bootloader handshake, firmware echo, homing,
// 16-byte frames with encoder counts from a scripted hand and its buttons). `glasssim live
// --device simulated` offers it to users, labelled as such; the tests drive the whole live path
// through it.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>

#include "io/falcon/falcon_device.h"
#include "io/falcon/falcon_firmware.h"
#include "io/falcon/falcon_frame.h"
#include "io/falcon/falcon_kinematics_stamper1997.h"
#include "io/falcon/falcon_usb.h"

namespace gs::falcon {

// The hand on the grip, as functions of the seconds since homing finished.
struct SimulatedHand {
  std::function<Vec3d(double)> position;        // [m] device frame
  std::function<std::uint8_t(double)> buttons;  // grip buttons, bits 0..3
};

struct SimulatedFalconOptions {
  SimulatedHand hand;
  int homing_frames = 50;          // [frames] in homing mode before the encoders report homed
  int unhomed_offset = 300;        // [ticks] encoder error until homed
  double unplug_after = -1;        // [s] after homing; < 0: never
  long long corrupt_echo_at = -1;  // firmware byte whose echo is wrong; < 0: none
  int corrupt_uploads = 1 << 30;   // how many uploads (from the first) get that wrong echo
  bool firmware_loaded = false;    // already runs firmware (it stays until power-off)
};

class SimulatedFalcon : public UsbLink {
 public:
  explicit SimulatedFalcon(SimulatedFalconOptions options);

  int control(std::uint8_t request, std::uint16_t value, std::uint16_t index) override;
  int bulk_write(const std::uint8_t* data, int n, int timeout_ms) override;
  int bulk_read(std::uint8_t* data, int capacity, int timeout_ms) override;
  std::string name() const override { return "simulated Falcon"; }

  // What the host has sent, for tests (any thread).
  long long firmware_bytes() const;  // of the last upload
  long long frames_answered() const;
  HostFrame last_host_frame() const;
  bool running() const;
  int opens() const;                        // times simulated_falcon_opener opened it
  long long frames_without_homing() const;  // frames after homing that lacked the homing bit
  void note_open();

 private:
  enum class Phase { kBootloader, kBootAnswered, kUploading, kRunning };

  bool unplugged() const;
  double hand_time() const;
  void answer(const HostFrame& host);

  SimulatedFalconOptions options_;
  Geometry geometry_;
  Vec3d theta_;  // [rad] arm angles, kept where the hand leaves the delta's reach
  mutable std::mutex mutex_;
  Phase phase_ = Phase::kBootloader;
  std::uint16_t divisor_ = kBaud9600;
  bool dtr_ = false;
  int latency_ms_ = 16;
  std::deque<std::uint8_t> to_host_;
  std::deque<std::uint8_t> probe_;  // last bytes seen by the bootloader
  FrameReader frames_;
  HostFrame last_host_;
  long long firmware_bytes_ = 0;
  long long frames_answered_ = 0;
  int homing_seen_ = 0;
  bool started_ = false;  // homed once: the hand's clock runs from then
  bool homed_ = false;    // homed now: kept only while every frame asks for homing
  int uploads_ = 0;
  int opens_ = 0;
  long long frames_without_homing_ = 0;
  std::chrono::steady_clock::time_point started_at_;
};

// Opens `device` each call, as reopening a USB device reaches the same device (its state kept).
LinkOpener simulated_falcon_opener(std::shared_ptr<SimulatedFalcon> device);

// The hand of `--device simulated` and of the sample session: heats a spot on the top of the
// pull-spike body, then grips it and pulls up (see tools/make-falcon-session).
SimulatedHand pull_spike_hand();
inline constexpr double kPullSpikeSessionSeconds = 1.0;  // [s] the pull's end, after the split

}  // namespace gs::falcon

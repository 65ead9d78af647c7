// Live driving: LiveSession brings a Falcon up (firmware, homing) and runs its 1 kHz I/O loop on
// its own thread; the simulation, paced to the wall clock, takes the hand at each step's end
// (wait_for_sample, at) and may hand back the grip reaction for force feedback. Unplugging ends
// the loop cleanly and keeps the log.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/tool_command.h"
#include "io/falcon/falcon_device.h"
#include "io/falcon/falcon_driver.h"
#include "io/falcon/falcon_frame.h"
#include "io/falcon/falcon_ftdi.h"
#include "io/falcon/falcon_log.h"
#include "io/falcon/falcon_usb.h"

namespace gs::falcon {

// Firmware uploads tried before giving up, the device closed and reopened between them (as
// libnifalcon's FalconCLIBase::initialise does, 10 times).
inline constexpr int kFirmwareAttempts = 10;

struct LiveOptions {
  FalconSpec spec;
  std::string record_path;             // "" = no log
  bool force_feedback = false;         // send the glass's pull to the motors
  std::vector<std::uint8_t> firmware;  // empty: the device must already run firmware
  double homing_timeout = 30;          // [s]
  double rate_hz = 1000;               // [Hz] I/O loop
};

struct LiveStatus {
  bool running = false;    // the I/O thread is looping
  bool unplugged = false;  // the loop ended because the device went away
  long long loops = 0;     // I/O iterations
  long long frames = 0;    // device frames received
  long long missed = 0;    // iterations without a device frame
  double elapsed = 0;      // [s] session (log) time: since homing, or the last restart_clock()
  std::string error;       // why the loop failed; "" when it did not
};

class LiveSession {
 public:
  // Opens the device with `open` (and again for each firmware retry).
  LiveSession(LinkOpener open, LiveOptions options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // Opens the log, loads firmware when given (up to kFirmwareAttempts times, reopening the device
  // in between), homes (the LED is red until the user has moved the grip through its range, then
  // green) and starts the I/O thread. Every frame sent asks for homing: the firmware keeps its
  // encoder origin only while it does (libnifalcon, FalconFirmware.h). RunError on failure.
  void start();
  // The tools at the newest device sample; `sample`, when given, receives that sample.
  ToolCommands latest(FalconSample* sample = nullptr) const;
  // The tools at session time t [s since homing] (commands_between the samples of the last
  // kHistorySeconds): a paced simulation asks for the device time its glass time stands for.
  ToolCommands at(double t) const;
  static constexpr double kHistorySeconds = 10;
  FalconSample latest_sample() const;
  // Restarts session time at 0 now (`live`: at the glass's first step) and begins the log afresh:
  // the samples since homing are dropped from it and from the history, so that `replay` of the
  // log gives the glass at each time the sample live did.
  void restart_clock();
  // Waits until the device has a sample at or after session time t, so that at(t) interpolates
  // instead of holding the newest sample; returns false when none came within `timeout` seconds
  // (a stalled or unplugged device) or the loop has ended.
  bool wait_for_sample(double t, double timeout) const;
  // The simulation's grip reaction [N, scene frame] (StepStats::grip_reaction), for feedback.
  void set_grip_reaction(const Vec3d& grip_reaction);
  LiveStatus status() const;
  // Ends the I/O thread (motors off) and closes the log. Throws RunError when the loop failed for
  // any reason but an unplug.
  void stop();
  const std::string& device_name() const { return device_name_; }

 private:
  void bring_up();
  void load_firmware_with_retries();
  void reopen();
  bool exchange(const HostFrame& out, DeviceFrame* in);
  HostFrame motor_frame(const Vec3d& kinematic, Vec3d* force) const;
  Vec3d track(const DeviceFrame& in, Vec3d* kinematic) const;
  void loop();
  void publish(const FalconSample& sample);

  LinkOpener open_;
  std::unique_ptr<UsbLink> link_;
  LiveOptions options_;
  std::string device_name_;
  SceneMapping mapping_;
  Geometry geometry_;
  std::unique_ptr<FtdiPort> port_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};

  std::mutex clock_mutex_;    // guards the two below once the loop runs
  double start_seconds_ = 0;  // [s] now_seconds() at session time 0
  std::unique_ptr<FalconLogWriter> writer_;

  mutable std::mutex mutex_;                 // guards the fields below
  mutable std::condition_variable sampled_;  // a sample was published or the loop ended
  FalconSample latest_;
  std::deque<FalconSample> history_;  // the samples of the last kHistorySeconds, oldest first
  Vec3d grip_reaction_;
  LiveStatus status_;
};

}  // namespace gs::falcon

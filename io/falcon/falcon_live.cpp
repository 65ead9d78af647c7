#include "io/falcon/falcon_live.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "io/falcon/falcon_firmware.h"
#include "io/falcon/falcon_force_feedback.h"

namespace gs::falcon {
namespace {

using Clock = std::chrono::steady_clock;

double now_seconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// Whole nanoseconds and nanometres, the log's resolution: a replay then sees exactly the times and
// positions seen live.
double whole_nanos(double x) {
  return std::round(x * 1e9) / 1e9;
}

}  // namespace

LiveSession::LiveSession(LinkOpener open, LiveOptions options)
    : open_(std::move(open)),
      link_(open_()),
      options_(std::move(options)),
      device_name_(link_->name()),
      mapping_(options_.spec),
      port_(std::make_unique<FtdiPort>(*link_)) {}

LiveSession::~LiveSession() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

bool LiveSession::exchange(const HostFrame& out, DeviceFrame* in) {
  const Frame bytes = encode_host(out);
  port_->write(bytes.data(), kFrameSize);
  FrameReader reader;
  std::uint8_t buf[kUsbPacketSize];
  // The firmware answers every frame at once; a few empty reads mean this one was lost.
  for (int attempt = 0; attempt < 4; ++attempt) {
    const int n = port_->read(buf, kUsbPacketSize, 5);
    for (const Frame& frame : reader.push(buf, n))
      if (decode_device(frame, in)) return true;
  }
  return false;
}

void LiveSession::reopen() {
  port_.reset();
  link_.reset();  // closed before it is opened again
  link_ = open_();
  port_ = std::make_unique<FtdiPort>(*link_);
}

void LiveSession::load_firmware_with_retries() {
  for (int attempt = 1;; ++attempt) {
    try {
      load_firmware(*port_, options_.firmware);
      return;
    } catch (const RunError& e) {
      const auto* usb = dynamic_cast<const UsbError*>(&e);
      if (usb && usb->code() == LIBUSB_ERROR_NO_DEVICE) throw;
      if (attempt == kFirmwareAttempts)
        throw RunError(std::string(e.what()) + " (" + std::to_string(attempt) +
                       " attempts, the device reopened between them)");
    }
    reopen();
  }
}

void LiveSession::bring_up() {
  if (!options_.firmware.empty()) {
    load_firmware_with_retries();
  } else {
    enter_normal_mode(*port_);
  }
  DeviceFrame in;
  HostFrame out;
  out.homing = true;
  out.leds = kLedRed;
  bool answered = false;
  for (int i = 0; i < 20 && !answered; ++i) answered = exchange(out, &in);
  if (!answered)
    throw RunError("no firmware answers on " + device_name_ +
                   ": pass the Novint firmware file with --firmware FILE (glasssim does not ship "
                   "it)");
  const auto period = std::chrono::duration<double>(1.0 / options_.rate_hz);
  const auto deadline = Clock::now() + std::chrono::duration<double>(options_.homing_timeout);
  while (in.homed != 7) {
    if (Clock::now() > deadline)
      throw RunError("the Falcon on " + device_name_ + " did not finish homing within " +
                     std::to_string(options_.homing_timeout) +
                     " s: move the grip slowly all the way in, out and around");
    std::this_thread::sleep_for(period);
    exchange(out, &in);
  }
}

void LiveSession::start() {
  if (!options_.record_path.empty())
    writer_ = std::make_unique<FalconLogWriter>(options_.record_path, options_.force_feedback);
  bring_up();
  start_seconds_ = now_seconds();
  {
    std::lock_guard lock(mutex_);
    status_.running = true;
  }
  thread_ = std::thread([this] { loop(); });
}

void LiveSession::publish(const FalconSample& sample) {
  {
    std::lock_guard lock(mutex_);
    latest_ = sample;
    history_.push_back(sample);
    while (history_.front().time < sample.time - kHistorySeconds) history_.pop_front();
    ++status_.frames;
  }
  sampled_.notify_all();
}

HostFrame LiveSession::motor_frame(const Vec3d& kinematic, Vec3d* force) const {
  HostFrame out;
  out.leds = kLedGreen;
  out.homing = true;
  if (!options_.force_feedback) return out;
  Vec3d reaction;
  {
    std::lock_guard lock(mutex_);
    reaction = grip_reaction_;
  }
  *force = feedback_force(mapping_, reaction);
  Vec3d torque;
  if (arm_torques(geometry_, kinematic, *force, &torque)) out.motor = motor_commands(torque);
  return out;
}

// Position from the encoders, Newton from the previous position so that it converges in a step
// or two; the arms reach a little past the box at its corners, and logs hold only what replays.
Vec3d LiveSession::track(const DeviceFrame& in, Vec3d* kinematic) const {
  const Vec3d theta = {encoder_to_angle(in.encoder[0]), encoder_to_angle(in.encoder[1]),
                       encoder_to_angle(in.encoder[2])};
  Vec3d p;
  if (forward_kinematics(geometry_, theta, *kinematic, &p)) *kinematic = p;
  const Workspace box;
  const Vec3d d = kinematic_to_device(*kinematic);
  return {std::clamp(d.x, box.min.x, box.max.x), std::clamp(d.y, box.min.y, box.max.y),
          std::clamp(d.z, box.min.z, box.max.z)};
}

void LiveSession::loop() {
  ModeToggle toggle(options_.spec.mode_button);
  Vec3d kinematic = kWorkspaceOrigin;
  Vec3d force;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));
  auto next = Clock::now();
  try {
    while (!stop_requested_) {
      DeviceFrame in;
      const bool got = exchange(motor_frame(kinematic, &force), &in);
      double t;
      {
        // A sample is timed, logged and published on one side of a restart_clock().
        std::lock_guard clock(clock_mutex_);
        t = whole_nanos(now_seconds() - start_seconds_);
        if (got) {
          FalconSample sample;
          sample.time = t;
          const Vec3d p = track(in, &kinematic);
          sample.position = {whole_nanos(p.x), whole_nanos(p.y), whole_nanos(p.z)};
          sample.buttons = in.buttons;
          sample.mode = toggle.update(in.buttons);
          sample.force = force;
          if (writer_) writer_->write(sample);
          publish(sample);
        }
      }
      {
        std::lock_guard lock(mutex_);
        ++status_.loops;
        if (!got) ++status_.missed;
        status_.elapsed = t;
      }
      next += period;
      // After a stall, pick the rhythm up again instead of racing to catch up.
      if (Clock::now() - next > 10 * period) next = Clock::now();
      std::this_thread::sleep_until(next);
    }
    DeviceFrame ignored;
    HostFrame off;
    off.homing = true;
    exchange(off, &ignored);  // motors off
  } catch (const UsbError& e) {
    std::lock_guard lock(mutex_);
    if (e.code() == LIBUSB_ERROR_NO_DEVICE) {
      status_.unplugged = true;
    } else {
      status_.error = e.what();
    }
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    status_.error = e.what();
  }
  {
    std::lock_guard lock(mutex_);
    status_.running = false;
  }
  sampled_.notify_all();
}

ToolCommands LiveSession::latest(FalconSample* sample) const {
  std::lock_guard lock(mutex_);
  if (sample) *sample = latest_;
  return commands_for(mapping_, latest_.position, latest_.buttons, latest_.mode);
}

ToolCommands LiveSession::at(double t) const {
  std::lock_guard lock(mutex_);
  if (history_.empty())
    return commands_for(mapping_, latest_.position, latest_.buttons, latest_.mode);
  return commands_between(mapping_, history_, t);
}

FalconSample LiveSession::latest_sample() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void LiveSession::restart_clock() {
  std::lock_guard clock(clock_mutex_);
  const double now = now_seconds();
  if (writer_) {
    const std::string path = writer_->path();
    writer_.reset();
    writer_ = std::make_unique<FalconLogWriter>(path, options_.force_feedback);
  }
  {
    std::lock_guard lock(mutex_);
    latest_.time = whole_nanos(latest_.time - (now - start_seconds_));
    history_.clear();
    status_.elapsed = 0;
  }
  start_seconds_ = now;
}

bool LiveSession::wait_for_sample(double t, double timeout) const {
  std::unique_lock lock(mutex_);
  auto sampled = [&] { return !history_.empty() && history_.back().time >= t; };
  sampled_.wait_for(lock, std::chrono::duration<double>(timeout),
                    [&] { return sampled() || !status_.running; });
  return sampled();
}

void LiveSession::set_grip_reaction(const Vec3d& grip_reaction) {
  std::lock_guard lock(mutex_);
  grip_reaction_ = grip_reaction;
}

LiveStatus LiveSession::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

void LiveSession::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
  writer_.reset();
  const LiveStatus s = status();
  if (!s.error.empty()) throw RunError("live Falcon session on " + device_name_ + ": " + s.error);
}

}  // namespace gs::falcon

#include "io/falcon/falcon_simulated.h"

#include <algorithm>
#include <thread>

namespace gs::falcon {

SimulatedFalcon::SimulatedFalcon(SimulatedFalconOptions options) : options_(std::move(options)) {
  if (options_.firmware_loaded) phase_ = Phase::kRunning;
  inverse_kinematics(geometry_, kWorkspaceOrigin, &theta_);
}

bool SimulatedFalcon::unplugged() const {
  return started_ && options_.unplug_after >= 0 && hand_time() >= options_.unplug_after;
}

double SimulatedFalcon::hand_time() const {
  if (!started_) return 0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_).count();
}

int SimulatedFalcon::control(std::uint8_t request, std::uint16_t value, std::uint16_t) {
  std::lock_guard lock(mutex_);
  if (unplugged()) return LIBUSB_ERROR_NO_DEVICE;
  switch (request) {
    case kFtdiReset:
      if (value == 1) to_host_.clear();
      return 0;
    case kFtdiModemControl:
      if (value & 0x0100) {
        const bool rising = !dtr_ && (value & 0x1);
        dtr_ = value & 0x1;
        // DTR pulsed high at the bootloader's rate restarts the device into its bootloader (the
        // upload handshake does this), dropping any firmware and homing.
        if (rising && divisor_ == kBaud9600) {
          phase_ = Phase::kBootloader;
          probe_.clear();
          homed_ = false;
          homing_seen_ = 0;
        }
      }
      return 0;
    case kFtdiBaudRate:
      divisor_ = value;
      // The uploaded firmware starts when the host leaves the upload baud rate.
      if (phase_ == Phase::kUploading && value == kBaud1500k && firmware_bytes_ > 0)
        phase_ = Phase::kRunning;
      return 0;
    case kFtdiLatencyTimer:
      latency_ms_ = std::max<int>(1, value);
      return 0;
    case kFtdiFlowControl:
    case kFtdiLineProperty:
      return 0;
    default:
      return LIBUSB_ERROR_PIPE;  // what an FTDI does with a request it does not know
  }
}

int SimulatedFalcon::bulk_write(const std::uint8_t* data, int n, int) {
  std::lock_guard lock(mutex_);
  if (unplugged()) return LIBUSB_ERROR_NO_DEVICE;
  switch (phase_) {
    case Phase::kBootloader:
      if (divisor_ != kBaud9600 || !dtr_) return n;  // the bootloader sees only line noise
      for (int i = 0; i < n; ++i) {
        probe_.push_back(data[i]);
        if (probe_.size() > 3) probe_.pop_front();
        if (probe_.size() == 3 && std::equal(probe_.begin(), probe_.end(), kBootProbe)) {
          to_host_.insert(to_host_.end(), kBootReply, kBootReply + 4);
          phase_ = Phase::kBootAnswered;
        }
      }
      return n;
    case Phase::kBootAnswered:
      if (divisor_ == kBaud140k && !dtr_ && data[0] == kUploadProbe) {
        to_host_.push_back(kUploadProbe);
        phase_ = Phase::kUploading;
        firmware_bytes_ = 0;
        ++uploads_;
      }
      return n;
    case Phase::kUploading:
      if (divisor_ != kBaud140k) return n;
      for (int i = 0; i < n; ++i) {
        const bool corrupt =
            firmware_bytes_ == options_.corrupt_echo_at && uploads_ <= options_.corrupt_uploads;
        to_host_.push_back(corrupt ? static_cast<std::uint8_t>(data[i] ^ 0xff) : data[i]);
        ++firmware_bytes_;
      }
      return n;
    case Phase::kRunning:
      if (divisor_ != kBaud1500k) return n;
      for (const Frame& frame : frames_.push(data, n)) {
        HostFrame host;
        if (decode_host(frame, &host)) answer(host);
      }
      return n;
  }
  return n;
}

void SimulatedFalcon::answer(const HostFrame& host) {
  last_host_ = host;
  // libnifalcon (FalconFirmware.h): the homing bit must be set in every packet for the Falcon to
  // stay homed; without it the encoders lose their origin and homing starts over.
  if (homed_ && !host.homing) {
    homed_ = false;
    homing_seen_ = 0;
    ++frames_without_homing_;
  }
  if (!homed_ && host.homing && ++homing_seen_ >= options_.homing_frames) {
    homed_ = true;
    if (!started_) started_at_ = std::chrono::steady_clock::now();
    started_ = true;
  }
  const double t = hand_time();
  const Workspace box;
  Vec3d p = options_.hand.position(t);
  p = {std::clamp(p.x, box.min.x, box.max.x), std::clamp(p.y, box.min.y, box.max.y),
       std::clamp(p.z, box.min.z, box.max.z)};
  // Where the delta cannot reach (the box's far corners) the arms stay where they last were, as a
  // hand pushing against the mechanism's end would find them.
  Vec3d theta;
  if (inverse_kinematics(geometry_, device_to_kinematic(p), &theta)) theta_ = theta;
  DeviceFrame out;
  const double angles[3] = {theta_.x, theta_.y, theta_.z};
  for (int i = 0; i < 3; ++i)
    out.encoder[i] = static_cast<std::int16_t>(angle_to_encoder(angles[i]) +
                                               (homed_ ? 0 : options_.unhomed_offset));
  out.buttons = started_ ? options_.hand.buttons(t) : 0;
  out.homed = homed_ ? 7 : 0;
  const Frame bytes = encode_device(out);
  to_host_.insert(to_host_.end(), bytes.begin(), bytes.end());
  ++frames_answered_;
}

int SimulatedFalcon::bulk_read(std::uint8_t* data, int capacity, int) {
  int latency;
  {
    std::lock_guard lock(mutex_);
    if (unplugged()) return LIBUSB_ERROR_NO_DEVICE;
    if (!to_host_.empty()) {
      data[0] = 0x01;  // FTDI modem status: the bits a real FT232 reports when idle
      data[1] = 0x60;  // line status: transmitter empty
      const int n = std::min<int>(capacity - kFtdiStatusBytes, static_cast<int>(to_host_.size()));
      std::copy_n(to_host_.begin(), n, data + kFtdiStatusBytes);
      to_host_.erase(to_host_.begin(), to_host_.begin() + n);
      return n + kFtdiStatusBytes;
    }
    latency = latency_ms_;
  }
  // Nothing to send: like the FTDI, answer status bytes only when the latency timer runs out.
  std::this_thread::sleep_for(std::chrono::milliseconds(latency));
  data[0] = 0x01;
  data[1] = 0x60;
  return kFtdiStatusBytes;
}

long long SimulatedFalcon::firmware_bytes() const {
  std::lock_guard lock(mutex_);
  return firmware_bytes_;
}

long long SimulatedFalcon::frames_answered() const {
  std::lock_guard lock(mutex_);
  return frames_answered_;
}

HostFrame SimulatedFalcon::last_host_frame() const {
  std::lock_guard lock(mutex_);
  return last_host_;
}

bool SimulatedFalcon::running() const {
  std::lock_guard lock(mutex_);
  return phase_ == Phase::kRunning;
}

int SimulatedFalcon::opens() const {
  std::lock_guard lock(mutex_);
  return opens_;
}

long long SimulatedFalcon::frames_without_homing() const {
  std::lock_guard lock(mutex_);
  return frames_without_homing_;
}

void SimulatedFalcon::note_open() {
  std::lock_guard lock(mutex_);
  ++opens_;
}

namespace {

// One opening of a shared simulated Falcon.
class SimulatedFalconLink : public UsbLink {
 public:
  explicit SimulatedFalconLink(std::shared_ptr<SimulatedFalcon> device)
      : device_(std::move(device)) {
    device_->note_open();
  }
  int control(std::uint8_t request, std::uint16_t value, std::uint16_t index) override {
    return device_->control(request, value, index);
  }
  int bulk_write(const std::uint8_t* data, int n, int timeout_ms) override {
    return device_->bulk_write(data, n, timeout_ms);
  }
  int bulk_read(std::uint8_t* data, int capacity, int timeout_ms) override {
    return device_->bulk_read(data, capacity, timeout_ms);
  }
  std::string name() const override { return device_->name(); }

 private:
  std::shared_ptr<SimulatedFalcon> device_;
};

}  // namespace

LinkOpener simulated_falcon_opener(std::shared_ptr<SimulatedFalcon> device) {
  return [device] { return std::make_unique<SimulatedFalconLink>(device); };
}

namespace {

// Linear 0 -> 1 between t0 and t1.
double ramp(double t, double t0, double t1) {
  return std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
}

}  // namespace

SimulatedHand pull_spike_hand() {
  // The timeline of scenarios/pull-spike.yaml, by hand. Device-frame heights (y is up) for the
  // default mapping (scale 0.25, rotation 90 degrees about x, offset z 0.03 m): device y -0.006 is
  // scene z 0.0285, the flame 1 mm above the body's top face at 0.0275; -0.014 is 0.0265, where the
  // scripted tweezers grip; 0.018 is 0.0345, where its pull ends.
  constexpr double kHeatY = -0.006, kGripY = -0.014, kPullY = 0.018;
  // [s] The hand's flame heats the spot, then dips to the grip point just before the switch; the
  // scene's bench torch keeps the neck hot into the pull (scenarios/falcon/pull-spike-falcon.yaml).
  constexpr double kHeatEnd = 0.40, kDip = 0.02;
  // [s] 8 mm up in 0.6 s, as the scripted pull; a faster one tears the gripped group off before
  // the neck stretches.
  constexpr double kPullEnd = 1.00;
  SimulatedHand hand;
  hand.position = [=](double t) {
    const double y = kHeatY + (kGripY - kHeatY) * ramp(t, kHeatEnd - kDip, kHeatEnd) +
                     (kPullY - kGripY) * ramp(t, kHeatEnd, kPullEnd);
    return Vec3d{0, y, 0};
  };
  hand.buttons = [=](double t) {
    std::uint8_t b = 0;
    // Mode presses of 40 ms (heat, then pull): a live session's first samples may come a few
    // milliseconds after homing on a loaded machine, and a missed press swaps the modes.
    if (t < 0.04 || (t >= kHeatEnd && t < kHeatEnd + 0.04)) b |= 0x2;
    if (t >= kHeatEnd) b |= 0x1;  // grip to the end
    return b;
  };
  return hand;
}

}  // namespace gs::falcon

// The Novint firmware's 16-byte serial frames (the firmware shipped with Novint's SDK, as
// documented by libnifalcon's FalconFirmwareNovintSDK). Both directions:
//   byte 0        '<'
//   bytes 1..12   three int16, each as four nibbles, least significant first, each nibble + 0x41
//                 (host -> device: motor commands; device -> host: encoder counts)
//   byte 13       a nibble field + 0x41: host -> device LEDs (green 0x2, blue 0x4, red 0x8) and
//                 homing mode (0x1); device -> host grip buttons (bits 0..3) and per-motor homed
//                 flags (bits 4..6)
//   byte 14       0x41 (unused; the device's is not always 0x41)
//   byte 15       '>'
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace gs::falcon {

inline constexpr int kFrameSize = 16;
using Frame = std::array<std::uint8_t, kFrameSize>;

enum Led : std::uint8_t { kLedGreen = 0x2, kLedBlue = 0x4, kLedRed = 0x8 };

struct HostFrame {
  std::array<std::int16_t, 3> motor = {0, 0, 0};  // [counts] per motor
  std::uint8_t leds = 0;                          // Led bits
  bool homing = false;                            // ask the firmware to home the encoders
};

struct DeviceFrame {
  std::array<std::int16_t, 3> encoder = {0, 0, 0};  // [ticks] per motor
  std::uint8_t buttons = 0;                         // grip buttons, bits 0..3
  std::uint8_t homed = 0;                           // bit i: motor i homed
};

Frame encode_host(const HostFrame& f);
Frame encode_device(const DeviceFrame& f);
// False when the frame is not well formed ('<', '>', nibble bytes in 0x41..0x50, byte 14 0x41).
bool decode_host(const Frame& bytes, HostFrame* f);
// Tolerant, as libnifalcon: false only without '<' first and '>' last; the other bytes give their
// low nibble after 0x41 is taken off.
bool decode_device(const Frame& bytes, DeviceFrame* f);

// Reassembles frames from a byte stream cut anywhere; bytes before a '<', a frame cut short by a
// '<' among its value bytes (1-13) and 16 bytes not ending in '>' are dropped (counted in
// `dropped`).
class FrameReader {
 public:
  // Appends bytes; returns the complete frames they finish, oldest first.
  std::vector<Frame> push(const std::uint8_t* data, int n);
  long long dropped() const { return dropped_; }

 private:
  Frame partial_{};
  int have_ = 0;
  long long dropped_ = 0;
};

}  // namespace gs::falcon

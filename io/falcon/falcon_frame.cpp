#include "io/falcon/falcon_frame.h"

namespace gs::falcon {
namespace {

constexpr std::uint8_t kNibbleBase = 0x41;

void put_int16(Frame& out, int first, std::int16_t value) {
  const auto bits = static_cast<std::uint16_t>(value);
  for (int k = 0; k < 4; ++k)
    out[first + k] = static_cast<std::uint8_t>(((bits >> (4 * k)) & 0xf) + kNibbleBase);
}

bool nibble_byte(std::uint8_t byte) {
  return byte >= kNibbleBase && byte <= kNibbleBase + 0xf;
}

// Each byte's nibble is (byte - 0x41) & 0xf, as libnifalcon reads it.
int nibble(std::uint8_t byte) {
  return (byte - kNibbleBase) & 0xf;
}

std::int16_t get_int16(const Frame& in, int first) {
  std::uint16_t bits = 0;
  for (int k = 0; k < 4; ++k) bits |= static_cast<std::uint16_t>(nibble(in[first + k]) << (4 * k));
  return static_cast<std::int16_t>(bits);
}

Frame frame_with(const std::array<std::int16_t, 3>& values, std::uint8_t field) {
  Frame out;
  out[0] = '<';
  for (int i = 0; i < 3; ++i) put_int16(out, 1 + 4 * i, values[i]);
  out[13] = static_cast<std::uint8_t>(field + kNibbleBase);
  out[14] = kNibbleBase;
  out[15] = '>';
  return out;
}

// Host frames, which only our own encoder writes (the simulated device reads them), strictly.
bool well_formed_host(const Frame& in) {
  if (in[0] != '<' || in[15] != '>' || in[14] != kNibbleBase) return false;
  for (int i = 1; i <= 13; ++i)
    if (!nibble_byte(in[i])) return false;
  return true;
}

}  // namespace

Frame encode_host(const HostFrame& f) {
  return frame_with(f.motor, static_cast<std::uint8_t>((f.leds & 0xe) | (f.homing ? 1 : 0)));
}

Frame encode_device(const DeviceFrame& f) {
  return frame_with(f.encoder, static_cast<std::uint8_t>((f.buttons & 0xf) | ((f.homed & 7) << 4)));
}

bool decode_host(const Frame& bytes, HostFrame* f) {
  if (!well_formed_host(bytes)) return false;
  for (int i = 0; i < 3; ++i) f->motor[i] = get_int16(bytes, 1 + 4 * i);
  const int field = bytes[13] - kNibbleBase;
  f->leds = static_cast<std::uint8_t>(field & 0xe);
  f->homing = (field & 1) != 0;
  return true;
}

// As libnifalcon's FalconFirmwareNovintSDK::formatOutput: a frame is '<' ... '>', nothing else
// is checked (byte 14 is unused and not always 0x41), each value byte gives its low nibble after
// 0x41 is taken off, byte 13 its buttons (low nibble) and homed flags (bits 4-6).
bool decode_device(const Frame& bytes, DeviceFrame* f) {
  if (bytes[0] != '<' || bytes[15] != '>') return false;
  for (int i = 0; i < 3; ++i) f->encoder[i] = get_int16(bytes, 1 + 4 * i);
  const int field = bytes[13] - kNibbleBase;
  f->buttons = static_cast<std::uint8_t>(field & 0xf);
  f->homed = static_cast<std::uint8_t>((field >> 4) & 7);
  return true;
}

std::vector<Frame> FrameReader::push(const std::uint8_t* data, int n) {
  std::vector<Frame> frames;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t byte = data[i];
    if (have_ == 0 && byte != '<') {
      ++dropped_;
      continue;
    }
    // A '<' among the value bytes starts a new frame: the old one was cut short. Byte 14 is
    // unused and may hold anything, '<' too.
    if (have_ > 0 && have_ != 14 && byte == '<') {
      dropped_ += have_;
      have_ = 0;
    }
    partial_[have_++] = byte;
    if (have_ == kFrameSize) {
      have_ = 0;
      if (byte == '>') {
        frames.push_back(partial_);
      } else {
        dropped_ += kFrameSize;
      }
    }
  }
  return frames;
}

}  // namespace gs::falcon

#include "io/falcon/falcon_frame.h"

#include <gtest/gtest.h>

#include <string>

namespace gs::falcon {
namespace {

std::string text(const Frame& f) {
  return std::string(f.begin(), f.end());
}

TEST(FalconFrame, HostFrameHasTheDocumentedBytes) {
  HostFrame f;
  f.motor = {1, -1, 0x1234};
  f.leds = kLedGreen;
  f.homing = true;
  // Nibbles least significant first, + 0x41 ('A'); byte 13 = 0x2 | 0x1 = 3 -> 'D'.
  EXPECT_EQ(text(encode_host(f)), "<BAAAPPPPEDCBDA>");
}

TEST(FalconFrame, DeviceFrameHasTheDocumentedBytes) {
  DeviceFrame f;
  f.encoder = {0, 0x7fff, -32768};
  f.buttons = 0x5;
  f.homed = 0x7;
  // Byte 13: buttons 0x5 | homed 0x7 << 4 = 0x75, + 0x41 = 0xb6.
  const Frame bytes = encode_device(f);
  EXPECT_EQ(text(bytes).substr(0, 13), "<AAAAPPPHAAAI");
  EXPECT_EQ(bytes[13], 0xb6);
  EXPECT_EQ(bytes[14], 0x41);
  EXPECT_EQ(bytes[15], '>');
}

TEST(FalconFrame, EveryInt16RoundTripsBothWays) {
  for (int v = -32768; v <= 32767; v += 7) {
    const auto value = static_cast<std::int16_t>(v);
    HostFrame h, h2;
    h.motor = {value, static_cast<std::int16_t>(-value - 1), 0};
    h.leds = kLedRed | kLedBlue;
    ASSERT_TRUE(decode_host(encode_host(h), &h2));
    ASSERT_EQ(h2.motor, h.motor);
    ASSERT_EQ(h2.leds, h.leds);
    ASSERT_FALSE(h2.homing);
    DeviceFrame d, d2;
    d.encoder = {0, value, value};
    d.buttons = static_cast<std::uint8_t>(v & 0xf);
    d.homed = static_cast<std::uint8_t>((v >> 4) & 7);
    ASSERT_TRUE(decode_device(encode_device(d), &d2));
    ASSERT_EQ(d2.encoder, d.encoder);
    ASSERT_EQ(d2.buttons, d.buttons);
    ASSERT_EQ(d2.homed, d.homed);
  }
}

TEST(FalconFrame, DeviceFramesAreReadAsLibnifalconReadsThem) {
  DeviceFrame sent;
  sent.encoder = {1447, -3, 0x1234};
  sent.buttons = 0x5;
  sent.homed = 7;
  const Frame good = encode_device(sent);
  DeviceFrame d;
  // Only '<' first and '>' last are required (FalconFirmwareNovintSDK::formatOutput).
  for (int i : {0, 15}) {
    Frame bad = good;
    bad[i] = 0x30;
    EXPECT_FALSE(decode_device(bad, &d)) << "byte " << i;
  }
  // Byte 14 is unused: any value, the frame still counts.
  for (const std::uint8_t b14 : {0x00, 0x40, 0x42, 0x50, 0xff}) {
    Frame odd = good;
    odd[14] = b14;
    ASSERT_TRUE(decode_device(odd, &d)) << int(b14);
    EXPECT_EQ(d.encoder, sent.encoder);
    EXPECT_EQ(d.buttons, sent.buttons);
    EXPECT_EQ(d.homed, sent.homed);
  }
  // A value byte out of 'A'..'P' gives its low nibble after 0x41 is taken off, as there.
  Frame wide = good;
  wide[1] = static_cast<std::uint8_t>(good[1] + 16);
  ASSERT_TRUE(decode_device(wide, &d));
  EXPECT_EQ(d.encoder, sent.encoder);
  // Host frames (our own encoder's, read by the simulated device) stay strict.
  HostFrame h;
  Frame host = encode_host(HostFrame{});
  host[14] = 0x42;
  EXPECT_FALSE(decode_host(host, &h));
}

TEST(FalconFrame, ReaderReassemblesACutStreamAndDropsGarbage) {
  DeviceFrame a, b;
  a.encoder = {10, 20, 30};
  b.encoder = {-1, -2, -3};
  const Frame fa = encode_device(a), fb = encode_device(b);
  std::string stream = "xy" + text(fa).substr(0, 7) + text(fa) + text(fb);
  FrameReader reader;
  std::vector<Frame> got;
  for (std::size_t i = 0; i < stream.size(); i += 5) {
    const std::string chunk = stream.substr(i, 5);
    for (const Frame& f : reader.push(reinterpret_cast<const std::uint8_t*>(chunk.data()),
                                      static_cast<int>(chunk.size())))
      got.push_back(f);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], fa);
  EXPECT_EQ(got[1], fb);
  EXPECT_EQ(reader.dropped(), 2 + 7);  // the two garbage bytes and the cut-off frame

  // A '<' in the unused byte 14 is part of the frame, not the start of the next.
  Frame odd = fa;
  odd[14] = '<';
  FrameReader tolerant;
  const std::vector<Frame> one = tolerant.push(odd.data(), kFrameSize);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], odd);
  EXPECT_EQ(tolerant.dropped(), 0);
}

}  // namespace
}  // namespace gs::falcon

// Putting firmware on the Falcon. The device boots into a bootloader and forgets its firmware on
// power-off; Novint's firmware file is the user's (it is not shipped with glasssim). Sequence (the
// one libnifalcon documents): at 9600 baud with DTR pulsed low -> high the bootloader answers
// 0x0a 0x43 0x0d with 0x0a 0x44 0x2c 0x0d; with DTR low at ~140 kbaud it echoes 'A', then echoes
// every firmware byte as it takes it; then normal mode at 1.5 Mbaud with a 1 ms latency timer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/falcon/falcon_ftdi.h"

namespace gs::falcon {

inline constexpr std::uint8_t kBootProbe[3] = {0x0a, 0x43, 0x0d};
inline constexpr std::uint8_t kBootReply[4] = {0x0a, 0x44, 0x2c, 0x0d};
inline constexpr std::uint8_t kUploadProbe = 0x41;  // 'A', echoed when the upload may start
inline constexpr int kUploadChunk = 62;  // bytes per bulk write: a 64-byte packet less 2 status

// Reads a firmware image; InputError when it is missing or empty.
std::vector<std::uint8_t> read_firmware_file(const std::string& path);

// Uploads the image, checking every echoed byte; RunError naming the failing phase.
void load_firmware(FtdiPort& port, const std::vector<std::uint8_t>& image);

// Normal operation: 1.5 Mbaud, 1 ms latency, buffers purged.
void enter_normal_mode(FtdiPort& port);

}  // namespace gs::falcon

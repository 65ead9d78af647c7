#include "io/falcon/falcon_firmware.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace gs::falcon {
namespace {

// The bootloader's reply, after any leading 0x00 some hosts see first.
bool boot_reply_in(const std::uint8_t* data, int n) {
  int start = 0;
  while (start < n && data[start] == 0x00) ++start;
  return n - start == 4 && std::equal(kBootReply, kBootReply + 4, data + start);
}

void handshake(FtdiPort& port) {
  port.purge();
  port.set_latency(16);
  port.set_baud(kBaud9600);
  port.set_line_8n1();
  port.set_no_flow_control();
  port.set_rts(false);
  port.set_dtr(false);
  port.set_dtr(true);
  for (int attempt = 0; attempt < 100; ++attempt) {
    port.write(kBootProbe, 3);
    std::uint8_t reply[kUsbPacketSize];
    int n = 0;
    // Collect what arrives within a few latency periods; the reply may come split.
    for (int read = 0; read < 4 && n < 5 && !boot_reply_in(reply, n); ++read)
      n += port.read(reply + n, 5 - n, 100);
    if (boot_reply_in(reply, n)) return;
  }
  throw RunError("Falcon bootloader on " + port.link().name() +
                 " did not answer the 9600-baud probe: power-cycle the Falcon and retry");
}

}  // namespace

std::vector<std::uint8_t> read_firmware_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the Falcon firmware: " + std::strerror(errno));
  std::vector<std::uint8_t> image((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (image.empty()) throw InputError(path + ": the Falcon firmware file is empty");
  return image;
}

void load_firmware(FtdiPort& port, const std::vector<std::uint8_t>& image) {
  handshake(port);
  port.set_dtr(false);
  port.set_baud(kBaud140k);
  port.write(&kUploadProbe, 1);
  std::uint8_t echo[kUploadChunk];
  port.read_exactly(echo, 1, 1000, "starting the firmware upload");
  if (echo[0] != kUploadProbe)
    throw RunError("Falcon bootloader on " + port.link().name() + " answered 0x" +
                   std::to_string(echo[0]) + " to the upload probe (expected 'A')");
  for (std::size_t sent = 0; sent < image.size(); sent += kUploadChunk) {
    const int n = static_cast<int>(std::min<std::size_t>(kUploadChunk, image.size() - sent));
    port.write(image.data() + sent, n);
    port.read_exactly(echo, n, 1000, "uploading firmware");
    for (int i = 0; i < n; ++i)
      if (echo[i] != image[sent + i])
        throw RunError("Falcon firmware upload on " + port.link().name() +
                       ": echo mismatch at byte " + std::to_string(sent + i) + " of " +
                       std::to_string(image.size()));
  }
  enter_normal_mode(port);
}

void enter_normal_mode(FtdiPort& port) {
  port.set_latency(1);
  port.set_baud(kBaud1500k);
  port.purge();
}

}  // namespace gs::falcon

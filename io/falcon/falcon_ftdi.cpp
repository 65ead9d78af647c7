#include "io/falcon/falcon_ftdi.h"

#include <algorithm>
#include <cstring>

namespace gs::falcon {

void FtdiPort::request(std::uint8_t req, std::uint16_t value, const char* what) {
  const int rc = link_.control(req, value, 0);
  if (rc < 0) throw UsbError(std::string("FTDI ") + what + " on " + link_.name(), rc);
}

void FtdiPort::purge() {
  request(kFtdiReset, 1, "purge RX");
  request(kFtdiReset, 2, "purge TX");
  pending_.clear();
}

void FtdiPort::set_baud(std::uint16_t divisor) {
  request(kFtdiBaudRate, divisor, "set baud rate");
}
void FtdiPort::set_line_8n1() {
  request(kFtdiLineProperty, 8, "set line 8N1");
}
void FtdiPort::set_no_flow_control() {
  request(kFtdiFlowControl, 0, "disable flow control");
}
void FtdiPort::set_dtr(bool high) {
  request(kFtdiModemControl, high ? 0x0101 : 0x0100, "set DTR");
}
void FtdiPort::set_rts(bool high) {
  request(kFtdiModemControl, high ? 0x0202 : 0x0200, "set RTS");
}
void FtdiPort::set_latency(int ms) {
  request(kFtdiLatencyTimer, static_cast<std::uint16_t>(ms), "set latency timer");
}

void FtdiPort::write(const std::uint8_t* data, int n) {
  while (n > 0) {
    const int rc = link_.bulk_write(data, n, 1000);
    if (rc < 0) throw UsbError("bulk write to " + link_.name(), rc);
    data += rc;
    n -= rc;
  }
}

int FtdiPort::read(std::uint8_t* data, int n, int timeout_ms) {
  if (pending_.empty()) {
    std::uint8_t packet[kUsbPacketSize];
    const int rc = link_.bulk_read(packet, kUsbPacketSize, timeout_ms);
    if (rc == LIBUSB_ERROR_TIMEOUT) return 0;
    if (rc < 0) throw UsbError("bulk read from " + link_.name(), rc);
    if (rc > kFtdiStatusBytes) pending_.assign(packet + kFtdiStatusBytes, packet + rc);
  }
  const int take = std::min<int>(n, static_cast<int>(pending_.size()));
  if (take > 0) std::memcpy(data, pending_.data(), take);  // memcpy from null is UB, even of 0
  pending_.erase(pending_.begin(), pending_.begin() + take);
  return take;
}

void FtdiPort::read_exactly(std::uint8_t* data, int n, int timeout_ms, const char* what) {
  int have = 0;
  int idle_reads = 0;
  while (have < n) {
    const int got = read(data + have, n - have, timeout_ms);
    // The FTDI answers an empty packet (status bytes only) every latency period; allow a few.
    if (got == 0 && ++idle_reads > 8)
      throw RunError(std::string("no answer from ") + link_.name() + " while " + what + " (got " +
                     std::to_string(have) + " of " + std::to_string(n) + " bytes)");
    if (got > 0) idle_reads = 0;
    have += got;
  }
}

}  // namespace gs::falcon

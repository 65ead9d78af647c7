// FTDI FT232 serial control over a UsbLink: the vendor requests libftdi documents (reset/purge,
// modem control, flow control, baud divisor, line properties, latency timer) and bulk I/O with
// the two status bytes of every incoming packet stripped.
#pragma once

#include <cstdint>
#include <vector>

#include "io/falcon/falcon_usb.h"

namespace gs::falcon {

enum FtdiRequest : std::uint8_t {
  kFtdiReset = 0,         // value 0 reset, 1 purge RX, 2 purge TX
  kFtdiModemControl = 1,  // value: state bits | mask << 8 (DTR 0x1, RTS 0x2)
  kFtdiFlowControl = 2,   // index high byte: 0 = none
  kFtdiBaudRate = 3,      // value: divisor of the 3 MHz clock (low 14 bits + fraction code)
  kFtdiLineProperty = 4,  // value: data bits | parity << 8 | stop bits << 11
  kFtdiLatencyTimer = 9,  // value: milliseconds
};

// Baud divisors of the three phases (3 MHz / divisor).
inline constexpr std::uint16_t kBaud9600 = 0x4138;   // 312.5: bootloader handshake
inline constexpr std::uint16_t kBaud140k = 0x0015;   // 21: firmware upload (142857 baud)
inline constexpr std::uint16_t kBaud1500k = 0x0002;  // 2: normal operation (1.5 Mbaud)

class FtdiPort {
 public:
  explicit FtdiPort(UsbLink& link) : link_(link) {}

  void purge();
  void set_baud(std::uint16_t divisor);
  void set_line_8n1();
  void set_no_flow_control();
  void set_dtr(bool high);
  void set_rts(bool high);
  void set_latency(int ms);

  void write(const std::uint8_t* data, int n);
  // Reads up to n data bytes, waiting at most timeout_ms for the first packet; returns the count
  // (0 on timeout).
  int read(std::uint8_t* data, int n, int timeout_ms);
  // Reads exactly n bytes or fails (RunError naming `what`) after timeout_ms without progress.
  void read_exactly(std::uint8_t* data, int n, int timeout_ms, const char* what);

  UsbLink& link() { return link_; }

 private:
  void request(std::uint8_t req, std::uint16_t value, const char* what);

  UsbLink& link_;
  std::vector<std::uint8_t> pending_;  // data bytes read but not yet consumed
};

}  // namespace gs::falcon

// The Falcon's USB side: an FTDI FT232 serial bridge (USB 0403:cb48) with bulk endpoints 0x02 (out)
// and 0x81 (in). UsbLink is the transport the driver talks through: the real one is libusb-1.0
// (falcon_libusb.h), the simulated Falcon (falcon_simulated.h) speaks the same bytes behind it.
// Return values follow libusb: >= 0 success, negative a LIBUSB_ERROR_* code.
#pragma once

#include <libusb-1.0/libusb.h>

#include <cstdint>
#include <string>

#include "core/error.h"

namespace gs::falcon {

inline constexpr std::uint16_t kFalconVendorId = 0x0403;   // FTDI
inline constexpr std::uint16_t kFalconProductId = 0xcb48;  // Novint Falcon
inline constexpr std::uint8_t kEndpointOut = 0x02;
inline constexpr std::uint8_t kEndpointIn = 0x81;
inline constexpr int kUsbPacketSize = 64;   // full-speed bulk packet
inline constexpr int kFtdiStatusBytes = 2;  // modem and line status at the start of each packet

class UsbLink {
 public:
  virtual ~UsbLink() = default;
  // FTDI vendor request (bmRequestType 0x40, host to device) on interface 0.
  virtual int control(std::uint8_t request, std::uint16_t value, std::uint16_t index) = 0;
  // Bulk write to kEndpointOut; returns the bytes written.
  virtual int bulk_write(const std::uint8_t* data, int n, int timeout_ms) = 0;
  // Bulk read of one packet from kEndpointIn (2 status bytes, then data); returns its length, or
  // LIBUSB_ERROR_TIMEOUT when nothing came in time.
  virtual int bulk_read(std::uint8_t* data, int capacity, int timeout_ms) = 0;
  virtual std::string name() const = 0;  // "usb 3-1.2" or "simulated Falcon"
};

// A failed transfer; code is the LIBUSB_ERROR_* value (LIBUSB_ERROR_NO_DEVICE: unplugged).
class UsbError : public RunError {
 public:
  UsbError(const std::string& what, int code)
      : RunError(what + ": " + libusb_error_name(code)), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace gs::falcon

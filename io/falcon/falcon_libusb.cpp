#include "io/falcon/falcon_libusb.h"

#include <string>

namespace gs::falcon {
namespace {

// bmRequestType of the FTDI requests: vendor, device recipient, host to device.
constexpr std::uint8_t kVendorOut = 0x40;

class Context {
 public:
  Context() {
    const int rc = libusb_init(&ctx_);
    if (rc < 0) throw UsbError("cannot start libusb", rc);
  }
  ~Context() { libusb_exit(ctx_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  libusb_context* get() const { return ctx_; }

 private:
  libusb_context* ctx_ = nullptr;
};

class DeviceList {
 public:
  explicit DeviceList(libusb_context* ctx) {
    const ssize_t n = libusb_get_device_list(ctx, &list_);
    if (n < 0) throw UsbError("cannot list USB devices", static_cast<int>(n));
    count_ = static_cast<int>(n);
  }
  ~DeviceList() { libusb_free_device_list(list_, 1); }
  DeviceList(const DeviceList&) = delete;
  DeviceList& operator=(const DeviceList&) = delete;

  // The index-th Falcon, or nullptr.
  libusb_device* falcon(int index) const {
    for (int i = 0; i < count_; ++i) {
      libusb_device_descriptor desc;
      if (libusb_get_device_descriptor(list_[i], &desc) < 0) continue;
      if (desc.idVendor == kFalconVendorId && desc.idProduct == kFalconProductId && index-- == 0)
        return list_[i];
    }
    return nullptr;
  }
  int falcons() const {
    int n = 0;
    while (falcon(n)) ++n;
    return n;
  }

 private:
  libusb_device** list_ = nullptr;
  int count_ = 0;
};

std::string location(libusb_device* dev) {
  std::uint8_t ports[8];
  const int n = libusb_get_port_numbers(dev, ports, 8);
  std::string name = "usb " + std::to_string(libusb_get_bus_number(dev));
  for (int i = 0; i < n; ++i) {
    name += i == 0 ? '-' : '.';
    name += std::to_string(ports[i]);
  }
  return name;
}

class LibusbLink : public UsbLink {
 public:
  LibusbLink(std::unique_ptr<Context> ctx, libusb_device_handle* handle, std::string name)
      : ctx_(std::move(ctx)), handle_(handle), name_(std::move(name)) {}
  ~LibusbLink() override {
    libusb_release_interface(handle_, 0);
    libusb_close(handle_);
  }

  int control(std::uint8_t request, std::uint16_t value, std::uint16_t index) override {
    return libusb_control_transfer(handle_, kVendorOut, request, value, index, nullptr, 0, 1000);
  }
  int bulk_write(const std::uint8_t* data, int n, int timeout_ms) override {
    int done = 0;
    const int rc = libusb_bulk_transfer(handle_, kEndpointOut, const_cast<std::uint8_t*>(data), n,
                                        &done, static_cast<unsigned>(timeout_ms));
    return rc < 0 && done == 0 ? rc : done;
  }
  int bulk_read(std::uint8_t* data, int capacity, int timeout_ms) override {
    int done = 0;
    const int rc = libusb_bulk_transfer(handle_, kEndpointIn, data, capacity, &done,
                                        static_cast<unsigned>(timeout_ms));
    return rc < 0 && done == 0 ? rc : done;
  }
  std::string name() const override { return name_; }

 private:
  std::unique_ptr<Context> ctx_;
  libusb_device_handle* handle_;
  std::string name_;
};

}  // namespace

int count_usb_falcons() {
  Context ctx;
  return DeviceList(ctx.get()).falcons();
}

std::unique_ptr<UsbLink> open_usb_falcon(int index) {
  auto ctx = std::make_unique<Context>();
  libusb_device_handle* handle = nullptr;
  std::string name;
  {
    DeviceList list(ctx->get());
    libusb_device* dev = list.falcon(index);
    if (!dev)
      throw RunError("no Novint Falcon (USB 0403:cb48) number " + std::to_string(index) +
                     " found: " + std::to_string(list.falcons()) +
                     " connected (try --device simulated for the simulated Falcon)");
    name = location(dev);
    const int rc = libusb_open(dev, &handle);
    if (rc == LIBUSB_ERROR_ACCESS)
      throw UsbError(
          "cannot open the Falcon on " + name + " (add a udev rule granting access to 0403:cb48)",
          rc);
    if (rc < 0) throw UsbError("cannot open the Falcon on " + name, rc);
  }
  libusb_set_auto_detach_kernel_driver(handle, 1);
  const int rc = libusb_claim_interface(handle, 0);
  if (rc < 0) {
    libusb_close(handle);
    throw UsbError("cannot claim the Falcon on " + name + " (is another program using it?)", rc);
  }
  return std::make_unique<LibusbLink>(std::move(ctx), handle, name);
}

}  // namespace gs::falcon

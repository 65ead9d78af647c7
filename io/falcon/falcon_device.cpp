#include "io/falcon/falcon_device.h"

#include "io/falcon/falcon_libusb.h"
#include "io/falcon/falcon_simulated.h"

namespace gs::falcon {

FalconDevice choose_falcon_device(const std::string& name, int index, bool firmware_given) {
  FalconDevice d;
  if (name == "usb") {
    d.open = [index] { return open_usb_falcon(index); };
  } else if (name == "simulated") {
    SimulatedFalconOptions options;
    options.hand = pull_spike_hand();
    options.firmware_loaded = !firmware_given;
    d.open = simulated_falcon_opener(std::make_shared<SimulatedFalcon>(std::move(options)));
    d.simulated = true;
  } else {
    throw InputError("--device '" + name + "' is not a device (allowed: usb, simulated)");
  }
  return d;
}

}  // namespace gs::falcon

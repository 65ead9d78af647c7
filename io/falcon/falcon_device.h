// Which Falcon a live session talks to: a Falcon on USB or the simulated one. The choice is made
// here from the user's words (`live --device NAME --index N`), so that app/ only passes them on.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "io/falcon/falcon_usb.h"

namespace gs::falcon {

// Opens the device; called again to reopen it after a failed firmware upload (libnifalcon's
// FalconCLIBase::initialise closes and reopens the Falcon between its tries).
using LinkOpener = std::function<std::unique_ptr<UsbLink>()>;

struct FalconDevice {
  LinkOpener open;
  bool simulated = false;  // the simulated Falcon with the sample session's scripted hand
};

// The names `--device` takes, for the CLI's check and help.
inline constexpr const char* kFalconDeviceNames[] = {"usb", "simulated"};

// "usb": the index-th Falcon on the bus (opened when `open` is called); "simulated": a simulated
// Falcon whose hand heats and pulls the pull-spike body, already running firmware unless the user
// uploads some (`firmware_given`). InputError for any other name.
FalconDevice choose_falcon_device(const std::string& name, int index, bool firmware_given);

}  // namespace gs::falcon

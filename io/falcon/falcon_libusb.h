// The real transport: a Falcon on USB through libusb-1.0.
#pragma once

#include <memory>

#include "io/falcon/falcon_usb.h"

namespace gs::falcon {

// Falcons (USB 0403:cb48) on the bus.
int count_usb_falcons();

// Opens the index-th Falcon and claims its interface (detaching a kernel serial driver). RunError
// naming the cause when there is none, it is busy, or access is denied.
std::unique_ptr<UsbLink> open_usb_falcon(int index = 0);

}  // namespace gs::falcon

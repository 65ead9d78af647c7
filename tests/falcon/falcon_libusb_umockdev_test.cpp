// The real libusb code path against a Falcon described to umockdev (tests/falcon/falcon.umockdev:
// an FTDI 0403:cb48 at usb 1-1). CTest runs this suite under umockdev-run; elsewhere it skips.
// umockdev cannot answer the FTDI's URBs without a recording from a real device, so transfers are
// tested through UsbLink with the simulated Falcon (falcon_live_test.cpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "io/falcon/falcon_libusb.h"

namespace gs::falcon {
namespace {

TEST(FalconLibusbUmockdev, EnumeratesAndOpensTheDescribedFalcon) {
  if (!std::getenv("UMOCKDEV_DIR")) GTEST_SKIP() << "runs under umockdev-run (ctest does that)";
  EXPECT_EQ(count_usb_falcons(), 1);
  try {
    open_usb_falcon(0);
    FAIL() << "umockdev has no usbdevfs handler without a recording; claiming must fail";
  } catch (const UsbError& e) {
    // Found at its bus location and opened; the claim is as far as a mock without URBs goes.
    EXPECT_EQ(std::string(e.what()),
              "cannot claim the Falcon on usb 1-1 (is another program using it?): "
              "LIBUSB_ERROR_OTHER");
  }
  try {
    open_usb_falcon(1);
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no Novint Falcon (USB 0403:cb48) number 1 found: 1 connected (try --device "
              "simulated for the simulated Falcon)");
  }
}

}  // namespace
}  // namespace gs::falcon

# glasssim_falcon: Falcon log format, replay driver, kinematics, firmware protocol, libusb transport,
# simulated device and live session.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

add_library(glasssim_falcon STATIC
  falcon_driver.cpp
  falcon_firmware.cpp
  falcon_force_feedback.cpp
  falcon_frame.cpp
  falcon_ftdi.cpp
  falcon_kinematics_stamper1997.cpp
  falcon_libusb.cpp
  falcon_live.cpp
  falcon_log.cpp
  falcon_session.cpp
  falcon_simulated.cpp
)
target_link_libraries(glasssim_falcon PUBLIC glasssim_io PkgConfig::LIBUSB Threads::Threads
  PRIVATE glasssim_warnings)

# Writes the sample session scenarios/falcon/pull-spike-session.csv (tools/make-falcon-session).
add_executable(glasssim_make_falcon_session make_falcon_session_main.cpp)
target_link_libraries(glasssim_make_falcon_session PRIVATE glasssim_falcon glasssim_warnings)

file(GLOB GLASSSIM_FALCON_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(glasssim_falcon_tests ${GLASSSIM_FALCON_TEST_SOURCES})
target_link_libraries(glasssim_falcon_tests PRIVATE glasssim_falcon glasssim_backends
  glasssim_analysis glasssim_test_headers GTest::gtest_main glasssim_warnings)
target_compile_definitions(glasssim_falcon_tests PRIVATE
  GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GS_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(glasssim_falcon_tests DISCOVERY_TIMEOUT 60  # the slow guard of tests/core
                     PROPERTIES LABELS unit ENVIRONMENT_MODIFICATION "GLASSSIM_SLOW_TESTS=unset:")

# The libusb enumeration path against a described Falcon, where umockdev is installed.
find_program(UMOCKDEV_RUN umockdev-run)
if(UMOCKDEV_RUN)
  add_test(NAME FalconLibusbUmockdev.UnderUmockdevRun
    COMMAND ${UMOCKDEV_RUN} -d ${CMAKE_CURRENT_SOURCE_DIR}/falcon.umockdev --
      $<TARGET_FILE:glasssim_falcon_tests> --gtest_filter=FalconLibusbUmockdev.*)
  set_tests_properties(FalconLibusbUmockdev.UnderUmockdevRun PROPERTIES LABELS unit
    FAIL_REGULAR_EXPRESSION "SKIPPED|FAILED")
endif()

# The sample session's first 0.05 s replayed beside the scripted pull-spike scene (a minute on 2 cores).
add_test(NAME slow.FalconSampleSession.Replay
         COMMAND glasssim_falcon_tests --gtest_filter=FalconSampleSession.Replay*)
set_tests_properties(slow.FalconSampleSession.Replay PROPERTIES LABELS slow TIMEOUT 900 COST 60
                     ENVIRONMENT "GLASSSIM_SLOW_TESTS=1")

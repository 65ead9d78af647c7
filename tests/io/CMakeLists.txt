# glasssim_io_tests: every *_test.cpp of this folder (scenario loading, dumps, PNG) in one binary.
file(GLOB GLASSSIM_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(glasssim_io_tests ${GLASSSIM_IO_TEST_SOURCES})
target_link_libraries(glasssim_io_tests PRIVATE glasssim_io glasssim_test_headers GTest::gtest_main
  glasssim_warnings)
target_compile_definitions(glasssim_io_tests PRIVATE
  GS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(glasssim_io_tests TEST_FILTER -HugeBodies.*
                     PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# A scene near the particle cap validates in well under a second by counting rows
# (core/body_rows.cpp); 20 s fails it where validation visits every lattice candidate again.
gtest_discover_tests(glasssim_io_tests TEST_FILTER HugeBodies.*
                     PROPERTIES LABELS unit TIMEOUT 20 DISCOVERY_TIMEOUT 60)

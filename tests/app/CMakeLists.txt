# End-to-end tests of the glasssim executable (exit codes, outputs, resume) and of the app's parts.
add_executable(glasssim_app_tests
  cli_test.cpp
  frame_writer_test.cpp
  resume_test.cpp
  shipped_scenes_test.cpp
)
target_link_libraries(glasssim_app_tests PRIVATE glasssim_app glasssim_test_headers GTest::gtest_main
  glasssim_warnings)
target_compile_definitions(glasssim_app_tests PRIVATE
  GS_GLASSSIM_EXE="$<TARGET_FILE:glasssim>"
  GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(glasssim_app_tests glasssim)
gtest_discover_tests(glasssim_app_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

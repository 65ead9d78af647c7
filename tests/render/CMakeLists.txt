add_executable(glasssim_render_tests
  camera_test.cpp
  frame_compare.cpp
  gl_context_test.cpp
  glow_test.cpp
  golden_frames_test.cpp
  render_frame_test.cpp
  render_test_scene.cpp
  splat_volume_test.cpp
)
target_link_libraries(glasssim_render_tests PRIVATE glasssim_render glasssim_io GTest::gtest_main
  glasssim_warnings)
target_compile_definitions(glasssim_render_tests PRIVATE
  GLASSSIM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
# Golden frames write failing images to golden-out/ in the test's working directory (this folder).
gtest_discover_tests(glasssim_render_tests TEST_FILTER "-Golden*"
  PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
gtest_discover_tests(glasssim_render_tests TEST_FILTER "Golden*"
  PROPERTIES LABELS golden DISCOVERY_TIMEOUT 60)

add_executable(glasssim_render_tests
  camera_test.cpp
  frame_compare.cpp
  gl_context_test.cpp
  glow_test.cpp
  golden_file.cpp
  golden_frames_test.cpp
  golden_scene_test.cpp
  render_frame_test.cpp
  render_test_scene.cpp
  splat_volume_test.cpp
)
target_link_libraries(glasssim_render_tests PRIVATE glasssim_render glasssim_io glasssim_backends
  glasssim_analysis glasssim_test_headers GTest::gtest_main glasssim_warnings)
# The GPU volume's pipelined frames (label gpu), where the CUDA backend is built.
if(GLASSSIM_HAVE_CUDA)
  target_sources(glasssim_render_tests PRIVATE gpu_pipelined_frames_test.cpp)
endif()
target_compile_definitions(glasssim_render_tests PRIVATE
  GLASSSIM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
# Golden frames write failing images to golden-out/ in the test's working directory (this folder).
# Gpu* draws on the NVIDIA EGL device: label gpu (GPU hosts; skipped elsewhere).
# One label each: gtest_discover_tests (CMake 3.25) flattens a list-valued LABELS.
gtest_discover_tests(glasssim_render_tests TEST_FILTER "-Golden*:Gpu*"
  PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
gtest_discover_tests(glasssim_render_tests TEST_FILTER "Golden*"
  PROPERTIES LABELS golden DISCOVERY_TIMEOUT 60)
gtest_discover_tests(glasssim_render_tests TEST_FILTER "Gpu*"
  PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
